#include "tdem/study/comparison.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

namespace tdem::study {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::ordered_json number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json flag(const std::optional<bool>& b) {
  return b ? nlohmann::ordered_json(*b) : nlohmann::ordered_json(nullptr);
}

/// Index of the first and the last impact stage in the summary (-1: none).
std::pair<int, int> impact_range(const io::RunSummary& s) {
  int first = -1, last = -1;
  for (std::size_t k = 0; k < s.stages.size(); ++k)
    if (s.stages[k].result.kind == StageKind::impact) {
      if (first < 0) first = static_cast<int>(k);
      last = static_cast<int>(k);
    }
  return {first, last};
}

double geometric_mean(const std::vector<double>& xs) {
  double s = 0.0;
  long n = 0;
  for (double x : xs)
    if (std::isfinite(x) && x > 0.0) {
      s += std::log(x);
      ++n;
    }
  return n > 0 ? std::exp(s / static_cast<double>(n)) : kNaN;
}

SystemMetrics metrics_of(const SystemRun& run) {
  SystemMetrics m;
  const VariantConfig& v = *run.variant;
  const io::RunSummary& s = run.summary;
  m.name = v.name;
  m.label = v.label;
  m.role = v.role;
  m.run_dir = run.run_dir;
  m.status = s.status;
  m.particles = s.particles;
  m.mass = s.mass;
  const auto& sim = v.scenario.config.simulation;
  m.mass_model = sim.dimension == 3                           ? "3d"
                 : sim.mass_model_2d == MassModel2D::cylinder ? "cylinder"
                                                              : "sphere";
  m.solid_fraction = s.solid_fraction;
  m.coordination = s.coordination;
  m.peak_temperature = s.temperature.peak;
  m.wall_clock = run.wall_clock;
  for (const StageConfig& st : v.scenario.config.stages)
    if (st.kind == StageKind::impact)
      m.hammer_energy += 0.5 * st.hammer_mass * st.hammer_speed * st.hammer_speed;
  const auto [first, last] = impact_range(s);
  m.solid_fraction_fill = m.coordination_fill = kNaN;
  m.damping_loss = m.elastic_stored = m.mean_rise = kNaN;
  const io::StageSummary* prep = first > 0 ? &s.stages[first - 1] : nullptr;
  if (prep) {
    m.solid_fraction_fill = prep->solid_fraction;
    m.coordination_fill = prep->coordination;
  }
  for (std::size_t k = 0; k < s.stages.size(); ++k) {
    const StageResult& r = s.stages[k].result;
    const double heat = r.friction_heat + r.damping_heat + r.plastic_heat;
    if (first >= 0 && static_cast<int>(k) < first)
      m.fill_heat += heat;
    else if (first >= 0 || r.kind != StageKind::fill)
      m.heat_generated += heat;
    else
      m.fill_heat += heat;
  }
  if (last >= 0) {
    const io::StageSummary& blow = s.stages[last];
    m.elastic_stored = blow.elastic;
    m.damping_loss = blow.dissipated - (prep ? prep->dissipated : 0.0);
    if (prep) m.mean_rise = blow.mean_temperature - prep->mean_temperature;
  }
  m.final_mean_temperature =
      s.stages.empty() ? s.temperature.mean : s.stages.back().mean_temperature;
  m.conductivity = s.conductivity.measured ? s.conductivity.conductivity : kNaN;
  m.diffusivity = s.conductivity.measured ? s.conductivity.diffusivity : kNaN;
  std::vector<double> halves;
  for (const io::ProbeSummary& p : s.probes) {
    ProbeMetrics q;
    q.name = p.name;
    q.position = p.position;
    q.members = p.members;
    q.A = p.fit.slope;
    q.B = p.fit.intercept;
    q.R2 = p.fit.r_squared;
    q.fit_t0 = p.fit_t0;
    q.fit_t1 = p.fit_t1;
    q.t_half = p.t_half;
    q.final_rise = p.final_rise;
    halves.push_back(p.t_half);
    m.probes.push_back(q);
  }
  m.t_half_geomean = geometric_mean(halves);
  return m;
}

const SystemMetrics* with_role(const Comparison& c, const char* role) {
  for (const SystemMetrics& s : c.systems)
    if (s.role == role && s.status == "completed") return &s;
  return nullptr;
}

Findings find(const Comparison& c) {
  Findings f;
  std::vector<std::pair<double, std::string>> r2;
  for (const SystemMetrics& s : c.systems)
    for (const ProbeMetrics& p : s.probes)
      if (std::isfinite(p.R2)) r2.emplace_back(p.R2, s.name + "/" + p.name);
  f.log_law_probes = static_cast<long>(r2.size());
  f.log_law_min_R2 = f.log_law_median_R2 = kNaN;
  if (!r2.empty()) {
    std::sort(r2.begin(), r2.end());
    f.log_law_min_R2 = r2.front().first;
    f.log_law_min_at = r2.front().second;
    const std::size_t n = r2.size();
    f.log_law_median_R2 = n % 2 ? r2[n / 2].first : 0.5 * (r2[n / 2 - 1].first + r2[n / 2].first);
    for (const auto& [x, at] : r2) f.log_law_probes_holding += x >= kLogLawR2;
    f.log_law_holds = f.log_law_min_R2 >= kLogLawR2;
  }
  const SystemMetrics* a = with_role(c, "A");
  const SystemMetrics* b = with_role(c, "B");
  const SystemMetrics* sc = with_role(c, "C");
  if (a && b) {
    if (std::isfinite(a->mean_rise) && std::isfinite(b->mean_rise))
      f.A_hotter_than_B = a->mean_rise > b->mean_rise;
    if (std::isfinite(a->peak_temperature) && std::isfinite(b->peak_temperature))
      f.A_peak_hotter_than_B = a->peak_temperature > b->peak_temperature;
  }
  f.t_half_ratio_C_A = kNaN;
  if (a && sc) {
    double log_sum = 0.0;
    for (const ProbeMetrics& pc : sc->probes)
      for (const ProbeMetrics& pa : a->probes)
        if (pc.name == pa.name && std::isfinite(pc.t_half) && std::isfinite(pa.t_half) &&
            pc.t_half > 0.0 && pa.t_half > 0.0) {
          log_sum += std::log(pc.t_half / pa.t_half);
          ++f.shared_probes;
          f.probes_C_faster += pc.t_half < pa.t_half;
        }
    if (f.shared_probes > 0) {
      f.t_half_ratio_C_A = std::exp(log_sum / static_cast<double>(f.shared_probes));
      f.C_faster_than_A = f.t_half_ratio_C_A < 1.0;
    }
    if (std::isfinite(sc->diffusivity) && std::isfinite(a->diffusivity))
      f.C_higher_diffusivity_than_A = sc->diffusivity > a->diffusivity;
  }
  return f;
}

std::string g(double x, int digits = 4) {
  return std::isfinite(x) ? fmt::format("{:.{}g}", x, digits) : "n/a";
}

}  // namespace

Comparison compare(const StudyConfig& study, const std::vector<SystemRun>& runs) {
  Comparison c;
  c.study_name = study.name;
  c.description = study.description;
  c.study_file = study.file;
  c.base = study.base;
  for (const SystemRun& r : runs) c.systems.push_back(metrics_of(r));
  c.findings = find(c);
  return c;
}

std::string comparison_json(const Comparison& c) {
  using json = nlohmann::ordered_json;
  json j;
  j["study"] = {{"name", c.study_name},        {"description", c.description},
                {"file", c.study_file},        {"base", c.base},
                {"parallel", c.parallel},      {"wall_clock_s", number(c.wall_clock)},
                {"tdem_version", TDEM_VERSION}};
  json systems = json::array();
  for (const SystemMetrics& s : c.systems) {
    json probes = json::array();
    for (const ProbeMetrics& p : s.probes) {
      json position = json::array();
      for (double x : p.position) position.push_back(number(x));
      probes.push_back({{"name", p.name},
                        {"position", position},
                        {"members", p.members},
                        {"A", number(p.A)},
                        {"B", number(p.B)},
                        {"R2", number(p.R2)},
                        {"fit_window_s", {number(p.fit_t0), number(p.fit_t1)}},
                        {"t_half_s", number(p.t_half)},
                        {"final_rise_K", number(p.final_rise)}});
    }
    systems.push_back({{"name", s.name},
                       {"label", s.label},
                       {"role", s.role},
                       {"run_dir", s.run_dir},
                       {"status", s.status},
                       {"particles", s.particles},
                       {"mass_kg", number(s.mass)},
                       {"solid_fraction", number(s.solid_fraction)},
                       {"solid_fraction_before_impact", number(s.solid_fraction_fill)},
                       {"coordination", number(s.coordination)},
                       {"coordination_before_impact", number(s.coordination_fill)},
                       {"hammer_energy_J", number(s.hammer_energy)},
                       {"heat_generated_J", number(s.heat_generated)},
                       {"fill_heat_J", number(s.fill_heat)},
                       {"damping_loss_J", number(s.damping_loss)},
                       {"elastic_stored_J", number(s.elastic_stored)},
                       {"peak_temperature_K", number(s.peak_temperature)},
                       {"mean_temperature_rise_K", number(s.mean_rise)},
                       {"final_mean_temperature_K", number(s.final_mean_temperature)},
                       {"effective_conductivity", number(s.conductivity)},
                       {"diffusivity_m2_per_s", number(s.diffusivity)},
                       {"t_half_geometric_mean_s", number(s.t_half_geomean)},
                       {"wall_clock_s", number(s.wall_clock)},
                       {"probes", probes}});
  }
  j["systems"] = systems;
  const Findings& f = c.findings;
  j["findings"] = {
      {"log_law_min_R2", number(f.log_law_min_R2)},
      {"log_law_min_R2_at", f.log_law_min_at},
      {"log_law_median_R2", number(f.log_law_median_R2)},
      {"log_law_R2_threshold", kLogLawR2},
      {"log_law_probes", f.log_law_probes},
      {"log_law_probes_holding", f.log_law_probes_holding},
      {"log_law_holds", flag(f.log_law_holds)},
      {"A_hotter_than_B", flag(f.A_hotter_than_B)},
      {"A_peak_hotter_than_B", flag(f.A_peak_hotter_than_B)},
      {"C_faster_than_A", flag(f.C_faster_than_A)},
      {"t_half_ratio_C_to_A", number(f.t_half_ratio_C_A)},
      {"shared_probes", f.shared_probes},
      {"probes_C_faster", f.probes_C_faster},
      {"C_higher_diffusivity_than_A", flag(f.C_higher_diffusivity_than_A)},
      {"definitions",
       {{"log_law_holds",
         fmt::format("every probe's fit dT = A ln t + B over its rise has R2 >= {}", kLogLawR2)},
        {"A_hotter_than_B",
         "the mean temperature of A's compact (heat-capacity weighted) rose more over the "
         "blow than B's"},
        {"A_peak_hotter_than_B", "A's highest sampled particle temperature exceeds B's"},
        {"C_faster_than_A",
         "the geometric mean over the probes both have of t_half(C) / t_half(A) is below 1 "
         "(the probes are the same boxes at the same heights)"},
        {"C_higher_diffusivity_than_A",
         "the effective diffusivity D_e = k_e / (rho c phi) of C's final contact network "
         "exceeds A's"}}}};
  return j.dump(2) + "\n";
}

namespace {

std::string mm(const std::vector<double>& pos) {
  return pos.size() >= 2 ? fmt::format("{:.1f}", pos[1] * 1e3) : "?";
}

double fraction(double part, double whole) {
  return whole > 0.0 ? part / whole : kNaN;
}

void explain_hotter(std::string& out, const SystemMetrics& a, const SystemMetrics& b,
                    const Findings& f) {
  const double fa = fraction(a.heat_generated, a.hammer_energy);
  const double fb = fraction(b.heat_generated, b.hammer_energy);
  const double dphi_a = a.solid_fraction - a.solid_fraction_fill;
  const double dphi_b = b.solid_fraction - b.solid_fraction_fill;
  out += fmt::format(
      "- **Denser packing, higher temperature?** The mean temperature of the compact rose by "
      "{} mK in A (dense) and {} mK in B (loose) over the blow: A is {}hotter. The peak "
      "particle temperatures were {} K (A) and {} K (B){}. The paper finds the denser "
      "packing hotter: this study **{}**.\n",
      g(a.mean_rise * 1e3), g(b.mean_rise * 1e3), *f.A_hotter_than_B ? "" : "not ",
      g(a.peak_temperature, 6), g(b.peak_temperature, 6),
      f.A_peak_hotter_than_B
          ? (*f.A_peak_hotter_than_B == *f.A_hotter_than_B
                 ? fmt::format("; by the peak, too, A is {}hotter",
                               *f.A_peak_hotter_than_B ? "" : "not ")
                 : fmt::format("; by the peak A is {}hotter (the two measures differ)",
                               *f.A_peak_hotter_than_B ? "" : "not "))
          : "",
      *f.A_hotter_than_B ? "agrees" : "disagrees");
  out += fmt::format(
      "  - Both systems hold {} mass of powder (A {} g, B {} g), so the mean rise is the heat "
      "of the blow over {} heat capacity: {} mJ in A, {} mJ in B, {} % and {} % of the "
      "punch's {} mJ (the walls keep a small share of it).\n",
      a.mass == b.mass ? "the same" : "about the same", g(a.mass * 1e3), g(b.mass * 1e3),
      a.mass == b.mass ? "the same" : "nearly the same", g(a.heat_generated * 1e3),
      g(b.heat_generated * 1e3), g(fa * 100, 3), g(fb * 100, 3), g(a.hammer_energy * 1e3));
  out += fmt::format(
      "  - The blow compacted A from a solid fraction of {} to {} ({:+.3f}) and B from {} to "
      "{} ({:+.3f}). Under the held punch the compact kept {} mJ (A) and {} mJ (B) of the "
      "blow as elastic energy; viscous damping (the stand-in for plastic work, not booked as "
      "heat, as in the paper) took {} mJ and {} mJ.\n",
      g(a.solid_fraction_fill, 3), g(a.solid_fraction, 3), dphi_a, g(b.solid_fraction_fill, 3),
      g(b.solid_fraction, 3), dphi_b, g(a.elastic_stored * 1e3), g(b.elastic_stored * 1e3),
      g(a.damping_loss * 1e3), g(b.damping_loss * 1e3));
  if (*f.A_hotter_than_B) return;
  std::string why =
      "  - Why the loose bed gets hotter here: frictional heat is made where particles slide "
      "past each other under load.";
  if (dphi_b > dphi_a)
    why += fmt::format(
        " The loose bed had room to rearrange: the same blow compacted it further ({:+.3f} "
        "against {:+.3f}), driving more sliding through it before it jammed.",
        dphi_b, dphi_a);
  if (a.elastic_stored > b.elastic_stored)
    why += fmt::format(
        " The dense bed is stiffer: it stopped the punch sooner and kept more of the blow as "
        "elastic energy ({} mJ against {} mJ), energy that never becomes heat.",
        g(a.elastic_stored * 1e3), g(b.elastic_stored * 1e3));
  const double all_a = a.heat_generated + a.damping_loss;
  const double all_b = b.heat_generated + b.damping_loss;
  if (std::isfinite(all_a) && std::isfinite(all_b))
    why += fmt::format(
        " Counting the damping loss as heat too (plastic work mostly ends as heat) would "
        "give {} mJ in A and {} mJ in B: {}.",
        g(all_a * 1e3), g(all_b * 1e3),
        all_b > all_a ? "B would still be the hotter" : "then A would be the hotter");
  why +=
      " This is what the model computes for the same powder at two densities with "
      "everything else equal (the same particles, mass, die, punch and blow). The paper's "
      "excerpt does not say how its systems were built or whether their masses were equal; "
      "a denser packing made of more particles in the same die (more contacts and more mass "
      "under the punch) is a different comparison, which may be why it finds the opposite.\n";
  out += why;
}

void explain_faster(std::string& out, const SystemMetrics& a, const SystemMetrics& c,
                    const Findings& f) {
  out += fmt::format(
      "- **Smaller uniform particles, faster heat transfer?** Over the {} probes both systems "
      "have, the half-rise times of C are {} times those of A (geometric mean; C is faster at "
      "{} of {}): C is {}faster. The paper finds heat moving faster through smaller uniform "
      "particles: by t_half this study **{}**.\n",
      f.shared_probes, g(f.t_half_ratio_C_A, 3), f.probes_C_faster, f.shared_probes,
      *f.C_faster_than_A ? "" : "not ", *f.C_faster_than_A ? "agrees" : "disagrees");
  if (f.C_higher_diffusivity_than_A)
    out += fmt::format(
        "  - The effective diffusivity of the compacts' contact networks, measured by a "
        "steady flux run between their bottom and top, is D_e = {} m^2/s in C and {} m^2/s "
        "in A (ratio {}): by the network itself, heat spreads {} through C.\n",
        g(c.diffusivity, 3), g(a.diffusivity, 3), g(c.diffusivity / a.diffusivity, 3),
        *f.C_higher_diffusivity_than_A ? "faster" : "more slowly");
  out += fmt::format(
      "  - After the blow C has a coordination of {} against {} in A and a solid fraction of "
      "{} against {}; its effective conductivity is {} against {} {}. A contact conducts "
      "H = 2 k a, and a smaller particle under the same punch carries a smaller force per "
      "contact, so a smaller contact radius a (Hertz: a ~ (F R)^(1/3)).\n",
      g(c.coordination, 3), g(a.coordination, 3), g(c.solid_fraction, 3), g(a.solid_fraction, 3),
      g(c.conductivity, 3), g(a.conductivity, 3),
      a.mass_model == "3d" ? "W/(m K)" : "W/K per m of depth");
  if (a.mass_model == "cylinder" && c.mass_model == "cylinder" && f.C_higher_diffusivity_than_A &&
      !*f.C_higher_diffusivity_than_A)
    out +=
        "  - Why smaller disks conduct more slowly here: the disks have one thickness t "
        "(mass_model_2d = \"cylinder\", the paper's \"dense disk element\"), so the heat "
        "capacity per area of the compact, rho c t phi, does not shrink with the disks, "
        "while the sheet conductance of a 2D contact network scales with the conductance "
        "per contact, H = 2 k a, times the coordination. At the same line load a contact "
        "carries F ~ R, so a ~ (F R)^(1/3) ~ R^(2/3) and D_e ~ R^(2/3) at equal "
        "coordination: the better-connected uniform packing makes up only part of it. "
        "Disks whose thickness scales with their radius (a monolayer of spheres, "
        "mass_model_2d = \"sphere\") have D_e ~ R^(-1/3) instead, and there smaller "
        "particles do conduct faster (docs/HVC_STUDY.md).\n";
  if (f.C_higher_diffusivity_than_A && *f.C_faster_than_A != *f.C_higher_diffusivity_than_A)
    out +=
        "  - The two measures disagree. t_half also depends on where the blow left its heat: "
        "each system's heat sits in its own places (under the punch, along the walls, in "
        "shear bands), and a probe's t_half measures how far that heat had to travel as much "
        "as how fast it travels. D_e is a property of the contact network alone; it is the "
        "cleaner answer to the paper's question.\n";
}

}  // namespace

std::string comparison_markdown(const Comparison& c) {
  std::string out;
  out += fmt::format("# Study `{}`\n\n", c.study_name);
  if (!c.description.empty()) out += c.description + "\n\n";
  out += fmt::format(
      "Written by tdem {} from study `{}` (base scenario: {}); {} systems, {} at a time, "
      "{:.1f} s of wall clock. Each system is one random packing: how much the findings "
      "move with another one, and the sources of every parameter, are in "
      "docs/HVC_STUDY.md.\n\n",
      TDEM_VERSION, c.study_file, c.base, c.systems.size(), c.parallel, c.wall_clock);

  out += "## Systems\n\n| | ";
  for (const SystemMetrics& s : c.systems) out += fmt::format("{} | ", s.name);
  out += "\n|---|";
  for (std::size_t k = 0; k < c.systems.size(); ++k) out += "---|";
  out += "\n";
  auto row = [&](const std::string& what, auto&& cell) {
    out += "| " + what + " | ";
    for (const SystemMetrics& s : c.systems) out += cell(s) + " | ";
    out += "\n";
  };
  row("what", [](const SystemMetrics& s) { return s.label; });
  row("status", [](const SystemMetrics& s) { return s.status; });
  row("particles", [](const SystemMetrics& s) { return fmt::format("{}", s.particles); });
  row("mass [g]", [](const SystemMetrics& s) { return g(s.mass * 1e3); });
  row("solid fraction before the blow",
      [](const SystemMetrics& s) { return g(s.solid_fraction_fill, 3); });
  row("solid fraction of the compact",
      [](const SystemMetrics& s) { return g(s.solid_fraction, 3); });
  row("coordination before / after", [](const SystemMetrics& s) {
    return g(s.coordination_fill, 3) + " / " + g(s.coordination, 3);
  });
  row("punch energy [mJ]", [](const SystemMetrics& s) { return g(s.hammer_energy * 1e3); });
  row("heat generated [mJ]", [](const SystemMetrics& s) {
    return g(s.heat_generated * 1e3) + " (" +
           g(100.0 * fraction(s.heat_generated, s.hammer_energy), 3) + " %)";
  });
  row("elastic energy held [mJ]", [](const SystemMetrics& s) { return g(s.elastic_stored * 1e3); });
  row("damping loss [mJ]", [](const SystemMetrics& s) { return g(s.damping_loss * 1e3); });
  row("mean temperature rise [mK]", [](const SystemMetrics& s) { return g(s.mean_rise * 1e3); });
  row("peak particle temperature [K]",
      [](const SystemMetrics& s) { return g(s.peak_temperature, 6); });
  row("k_e of the compact [W/K per m depth]",
      [](const SystemMetrics& s) { return g(s.conductivity, 3); });
  row("diffusivity D_e [m^2/s]", [](const SystemMetrics& s) { return g(s.diffusivity, 3); });
  row("t_half, geometric mean over probes [s]",
      [](const SystemMetrics& s) { return g(s.t_half_geomean, 3); });
  row("wall clock [s]", [](const SystemMetrics& s) { return g(s.wall_clock, 3); });

  out +=
      "\n## Probes: dT = A ln t + B over each probe's rise (t in s since the relaxation began)\n\n";
  out +=
      "| system | probe | height [mm] | particles | A [mK] | B [mK] | R² | window [s] | t_half [s] "
      "| final change [mK] |\n";
  out += "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const SystemMetrics& s : c.systems)
    for (const ProbeMetrics& p : s.probes)
      out +=
          fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} – {} | {} | {} |\n", s.name, p.name,
                      mm(p.position), p.members, g(p.A * 1e3, 3), g(p.B * 1e3, 3), g(p.R2, 3),
                      g(p.fit_t0, 3), g(p.fit_t1, 3), g(p.t_half, 3), g(p.final_rise * 1e3, 3));

  const Findings& f = c.findings;
  out += "\n## Findings (measured)\n\n";
  if (f.log_law_holds) {
    out += fmt::format(
        "- **Logarithmic rise at a fixed location?** The fit dT = A ln t + B over each "
        "probe's rise (from 10 % to 90 % of its final change) reaches R² >= {} at {} of {} "
        "probes; the median R² is {}, the lowest {} ({}). The paper reports a logarithmic "
        "rise: this study **{}**{}.\n",
        kLogLawR2, f.log_law_probes_holding, f.log_law_probes, g(f.log_law_median_R2, 3),
        g(f.log_law_min_R2, 3), f.log_law_min_at,
        *f.log_law_holds                                   ? "agrees at every probe"
        : f.log_law_probes_holding * 2 >= f.log_law_probes ? "agrees at most probes"
                                                           : "does not confirm it",
        *f.log_law_holds
            ? ""
            : ". The rise cannot stay logarithmic for long in a closed die: the heat of the "
              "blow is a short pulse, not the steady source of the line-source solution "
              "(docs/MODEL.md §1), so at every probe the rise ends on the compact's final, "
              "uniform temperature, and a probe near where the heat was made first warms and then "
              "cools; the probes below R² = 0.95 are those whose curve bends (see the "
              "figures)");
  } else {
    out += "- **Logarithmic rise at a fixed location?** No probe could be fitted.\n";
  }
  const SystemMetrics* a = with_role(c, "A");
  const SystemMetrics* b = with_role(c, "B");
  const SystemMetrics* sc = with_role(c, "C");
  if (a && b && f.A_hotter_than_B) {
    explain_hotter(out, *a, *b, f);
  } else {
    out +=
        "- **Denser packing, higher temperature?** Not measured: the study needs completed "
        "systems with roles A and B.\n";
  }
  if (a && sc && f.C_faster_than_A) {
    explain_faster(out, *a, *sc, f);
  } else {
    out +=
        "- **Smaller uniform particles, faster heat transfer?** Not measured: the study "
        "needs completed systems with roles A and C and probes they share.\n";
  }
  out += "\n## Definitions\n\n";
  out +=
      "- *log law holds*: R² >= 0.95 of the least-squares fit dT = A ln t + B at a probe, "
      "over its rise (the samples from the last one at <= 10 % of its final change to the "
      "first at >= 90 %), t in seconds since the relaxation began.\n"
      "- *hotter* (A_hotter_than_B): a larger rise of the compact's heat-capacity-weighted "
      "mean temperature over the blow (from the end of the fill to the end of the impact). "
      "A_peak_hotter_than_B compares the highest sampled particle temperature instead.\n"
      "- *faster* (C_faster_than_A): the geometric mean over the probes both systems have "
      "(the same boxes at the same heights) of t_half(C) / t_half(A) is below 1; t_half is "
      "the time a probe takes to reach half its final change in the relaxation.\n"
      "- *diffusivity*: D_e = k_e / C, k_e from a steady flux run between the bottom and top "
      "tenth of the compact on its final contact network, C the heat capacity per area of "
      "the measuring box.\n";
  return out;
}

}  // namespace tdem::study
