#include "tdem/scenario/scenario_writer.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "tdem/contact/contact_laws.hpp"
#include "tdem/scenario/scenario_stages.hpp"

namespace tdem::scenario {

namespace {

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == 0x7f) {
      out += fmt::format("\\u{:04x}", c);
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string num(double x) {
  return fmt::format("{}", x);
}
std::string boolean(bool b) {
  return b ? "true" : "false";
}

std::string vec(const Vec3d& v, int dim) {
  return dim == 2 ? fmt::format("[{}, {}]", v[0], v[1])
                  : fmt::format("[{}, {}, {}]", v[0], v[1], v[2]);
}

std::string vec_list(const std::vector<Vec3d>& vs, int dim) {
  std::string out = "[\n";
  for (const auto& v : vs) out += "  " + vec(v, dim) + ",\n";
  return out + "]";
}

std::string num_list(const std::vector<double>& xs) {
  std::string out = "[";
  for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + num(xs[i]);
  return out + "]";
}

struct Writer {
  std::string text;
  void line(const std::string& key, const std::string& value) {
    text += key + " = " + value + "\n";
  }
  void header(const std::string& h) { text += (text.empty() ? "" : "\n") + h + "\n"; }
};

const char* thermal_name(WallThermal t) {
  switch (t) {
    case WallThermal::adiabatic:
      return "adiabatic";
    case WallThermal::fixed_temperature:
      return "fixed_temperature";
    case WallThermal::heat_flux:
      return "heat_flux";
  }
  return "adiabatic";
}

const char* source_name(ParticleSource s) {
  switch (s) {
    case ParticleSource::list:
      return "list";
    case ParticleSource::csv:
      return "csv";
    case ParticleSource::lammps_dump:
      return "lammps_dump";
    case ParticleSource::lattice:
      return "lattice";
    case ParticleSource::random:
      return "random";
  }
  return "list";
}

/// contact_law and the values its keys were given (a law's default key is left out).
void write_contact_law(Writer& w, int law, const std::array<double, kLawKeys>& values) {
  const LawInfo info = law_info(law);
  w.line("contact_law", quote(std::string(info.name)));
  for (std::size_t k = 0; k < info.keys.size(); ++k)
    if (!std::isnan(values[k])) w.line(std::string(info.keys[k].name), num(values[k]));
}

void write_block(Writer& w, const ParticleBlockConfig& b, int dim) {
  w.header("[[particles]]");
  w.line("source", quote(source_name(b.source)));
  if (!b.material.empty()) w.line("material", quote(b.material));
  if (b.temperature) w.line("temperature", num(*b.temperature));
  if (b.velocities.empty()) w.line("velocity", vec(b.velocity, dim));
  w.line("fixed", boolean(b.fixed));
  w.line("fixed_temperature", boolean(b.fixed_temperature));
  w.line("overlap_tolerance", num(b.overlap_tolerance));
  switch (b.source) {
    case ParticleSource::list:
      if (b.radius)
        w.line("radius", num(*b.radius));
      else
        w.line("radii", num_list(b.radii));
      if (!b.velocities.empty()) w.line("velocities", vec_list(b.velocities, dim));
      w.line("positions", vec_list(b.positions, dim));
      break;
    case ParticleSource::csv:
    case ParticleSource::lammps_dump: {
      w.line("file", quote(std::filesystem::absolute(b.path).lexically_normal().string()));
      if (!b.types.empty()) {
        std::string t = "[";
        for (std::size_t i = 0; i < b.types.size(); ++i) t += (i ? ", " : "") + quote(b.types[i]);
        w.line("types", t + "]");
      }
      break;
    }
    case ParticleSource::lattice:
      w.line("spacing", num(b.spacing));
      w.line("counts", dim == 2
                           ? fmt::format("[{}, {}]", b.counts[0], b.counts[1])
                           : fmt::format("[{}, {}, {}]", b.counts[0], b.counts[1], b.counts[2]));
      w.line("origin", vec(b.origin, dim));
      w.line("radius", num(*b.radius));
      break;
    case ParticleSource::random:
      w.line("box_min", vec(b.box_min, dim));
      w.line("box_max", vec(b.box_max, dim));
      w.line("count", fmt::format("{}", b.count));
      if (b.radius) {
        w.line("radius", num(*b.radius));
      } else {
        w.line("radius_min", num(b.radius_min));
        w.line("radius_max", num(b.radius_max));
        if (b.distribution != RadiusDistributionKind::uniform) {
          w.line("distribution",
                 quote(b.distribution == RadiusDistributionKind::normal ? "normal" : "lognormal"));
          w.line("radius_mean", num(b.radius_mean));
          w.line("radius_sd", num(b.radius_sd));
        }
      }
      w.line("attempts", fmt::format("{}", b.attempts));
      break;
  }
}

void write_stage(Writer& w, const StageConfig& s, const StageContactOverride& contact, int dim) {
  w.header("[[stage]]");
  w.line("type", quote(stage_type_name(s.kind)));
  w.line("name", quote(s.name));
  w.line("duration", num(s.duration));
  if (s.kind != StageKind::relax) w.line("check_interval", num(s.check_interval));
  if (s.kind == StageKind::fill || s.kind == StageKind::impact) {
    if (s.kinetic_energy_per_particle)
      w.line("kinetic_energy_per_particle", num(*s.kinetic_energy_per_particle));
    else
      w.line("quiet_speed", num(s.quiet_speed));
  }
  switch (s.kind) {
    case StageKind::fill:
      w.line("mode", quote(s.fill_mode == FillMode::grow ? "grow" : "settle"));
      if (s.fill_mode == FillMode::grow) {
        w.line("target_solid_fraction", num(s.target_solid_fraction));
        w.line("growth_rate", num(s.growth_rate));
      }
      if (contact.friction) w.line("friction", num(*contact.friction));
      if (contact.rolling_friction) w.line("rolling_friction", num(*contact.rolling_friction));
      if (s.measure_box) {
        std::vector<double> box;
        for (int d = 0; d < dim; ++d) box.push_back((*s.measure_box)[d]);
        for (int d = 0; d < dim; ++d) box.push_back((*s.measure_box)[3 + d]);
        w.line("measure_box", num_list(box));
      }
      break;
    case StageKind::impact:
      w.line("hammer", quote(s.hammer));
      w.line("hammer_mass", num(s.hammer_mass));
      w.line("hammer_speed", num(s.hammer_speed));
      w.line("hammer_gap", num(s.hammer_gap));
      w.line("hold_hammer", boolean(s.hold_hammer));
      break;
    case StageKind::relax:
      w.line("solver", quote(s.solver == RelaxSolver::implicit ? "implicit" : "explicit"));
      if (s.solver == RelaxSolver::implicit) {
        w.line("first_step", num(s.first_step));
        w.line("step_growth", num(s.step_growth));
        w.line("max_step", num(s.max_step));
      }
      w.line("samples_per_decade", num(s.samples_per_decade));
      w.line("first_sample", num(s.first_sample));
      w.line("reequilibrate_threshold", num(s.reequilibrate_threshold));
      w.line("reequilibrate_steps", fmt::format("{}", s.reequilibrate_steps));
      break;
    case StageKind::run:
      break;
  }
}

void write_probe(Writer& w, const ProbeConfig& p, int dim) {
  w.header("[[probe]]");
  w.line("name", quote(p.name));
  if (p.box) {
    w.line("box_min", vec(p.box_min, dim));
    w.line("box_max", vec(p.box_max, dim));
  } else {
    w.line("point", vec(p.point, dim));
  }
}

}  // namespace

std::string resolved_scenario_toml(const ScenarioConfig& cfg) {
  const int dim = cfg.dimension();
  Writer w;
  w.text = "# scenario resolved by tdem " TDEM_VERSION ": every default filled in\n";
  const SimulationConfig& s = cfg.simulation;
  w.header("[simulation]");
  w.line("dimension", fmt::format("{}", dim));
  if (!cfg.stages_given) w.line("duration", num(s.duration));
  if (s.dt) w.line("dt", num(*s.dt));
  w.line("dt_safety", num(s.dt_safety));
  w.line("impact_speed", num(s.impact_speed));
  w.line("gravity", vec(s.gravity, dim));
  w.line("skin", num(s.skin));
  if (dim == 2) {
    const bool cyl = s.mass_model_2d == MassModel2D::cylinder;
    w.line("mass_model_2d", quote(cyl ? "cylinder" : "sphere"));
    if (cyl) w.line("thickness", num(s.thickness));
  }
  w.line("damping_model",
         quote(s.damping_model == DampingModel::liggghts ? "liggghts" : "calibrated"));
  w.line("rolling_resistance", boolean(s.rolling_resistance));
  w.line("seed", fmt::format("{}", s.seed));

  const ThermalConfig& t = cfg.thermal;
  w.header("[thermal]");
  w.line("enabled", boolean(t.enabled));
  w.line("conduction", boolean(t.conduction));
  w.line("frictional_heat", boolean(t.frictional_heat));
  w.line("damping_heat", boolean(t.damping_heat));
  w.line("thermal_expansion", boolean(t.thermal_expansion));
  w.line("initial_temperature", num(t.initial_temperature));
  w.line("reference_temperature", num(t.reference_temperature));
  w.line("interval", fmt::format("{}", t.interval));
  w.line("substep", boolean(t.substep));
  if (t.contact_radius_correction)
    w.line("contact_radius_correction", num(*t.contact_radius_correction));

  for (const Material& m : cfg.materials) {
    w.header("[[material]]");
    w.line("name", quote(m.name));
    write_contact_law(w, m.contact_law, m.law_values);
    w.line("density", num(m.density));
    w.line("youngs_modulus", num(m.youngs_modulus));
    w.line("poisson_ratio", num(m.poisson_ratio));
    if (m.contact_law == 0) w.line("restitution", num(m.restitution));
    w.line("friction", num(m.friction));
    w.line("rolling_friction", num(m.rolling_friction));
    w.line("conductivity", num(m.conductivity));
    w.line("specific_heat", num(m.specific_heat));
    w.line("expansion", num(m.expansion));
  }
  for (const MaterialPairConfig& p : cfg.material_pairs) {
    w.header("[[material_pair]]");
    w.line("materials", fmt::format("[{}, {}]", quote(p.a), quote(p.b)));
    if (p.restitution) w.line("restitution", num(*p.restitution));
    if (p.friction) w.line("friction", num(*p.friction));
    if (p.rolling_friction) w.line("rolling_friction", num(*p.rolling_friction));
    if (p.contact_law) write_contact_law(w, *p.contact_law, p.law_values);
  }
  for (const WallConfig& c : cfg.walls) {
    w.header("[[wall]]");
    w.line("name", quote(c.name));
    const bool plane = c.kind == WallKind::plane;
    w.line("type", quote(std::string(geometry_name(c.kind))));
    w.line("point", vec(c.point, dim));
    w.line(plane ? "normal" : "axis", vec(c.normal, dim));
    if (!plane) w.line("radius", num(c.radius));
    w.line("material", quote(c.material));
    w.line("velocity", vec(c.velocity, dim));
    w.line("mass", num(c.mass));
    w.line("thermal", quote(thermal_name(c.thermal)));
    if (c.thermal == WallThermal::fixed_temperature) w.line("temperature", num(c.temperature));
    if (c.thermal == WallThermal::heat_flux) w.line("heat_flux", num(c.heat_flux));
  }
  for (const ParticleBlockConfig& b : cfg.particle_blocks) write_block(w, b, dim);
  for (const RegionConfig& g : cfg.regions) {
    w.header("[[region]]");
    w.line("min", vec(g.min, dim));
    w.line("max", vec(g.max, dim));
    if (g.temperature) w.line("temperature", num(*g.temperature));
    if (g.fixed) w.line("fixed", boolean(*g.fixed));
    if (g.fixed_temperature) w.line("fixed_temperature", boolean(*g.fixed_temperature));
  }
  if (cfg.stages_given)
    for (std::size_t k = 0; k < cfg.stages.size(); ++k)
      write_stage(w, cfg.stages[k],
                  k < cfg.stage_contact.size() ? cfg.stage_contact[k] : StageContactOverride{},
                  dim);
  for (const ProbeConfig& p : cfg.probes) write_probe(w, p, dim);
  w.header("[output]");
  w.line("snapshot_interval", num(cfg.output.snapshot_interval));
  w.line("vtk", boolean(cfg.output.vtk));
  w.line("energy_interval", num(cfg.output.energy_interval));
  w.line("progress_interval", num(cfg.output.progress_interval));
  w.line("probe_interval", num(cfg.output.probe_interval));
  w.line("checkpoint_interval", num(cfg.output.checkpoint_interval));
  w.line("checkpoint_steps", std::to_string(cfg.output.checkpoint_steps));
  w.line("checkpoint_samples", std::to_string(cfg.output.checkpoint_samples));
  w.line("relax_snapshots_per_decade", num(cfg.output.relax_snapshots_per_decade));
  if (cfg.output.fit_rise) {
    w.line("fit_window", quote("rise"));
    w.line("fit_rise_fractions",
           num_list({cfg.output.fit_rise_fractions[0], cfg.output.fit_rise_fractions[1]}));
  } else if (cfg.output.fit_window) {
    w.line("fit_window", num_list({(*cfg.output.fit_window)[0], (*cfg.output.fit_window)[1]}));
  }
  const HealthLimits& h = cfg.checks;
  w.header("[checks]");
  w.line("max_overlap_ratio", num(h.max_overlap_ratio));
  w.line("energy_growth", num(h.energy_growth));
  w.line("domain_margin", num(h.domain_margin));
  w.line("check_domain", boolean(h.check_domain));
  w.line("interval", std::to_string(h.interval));
  if (h.domain_box) {
    std::vector<double> box;
    for (int k = 0; k < dim; ++k) box.push_back((*h.domain_box)[k]);
    for (int k = 0; k < dim; ++k) box.push_back((*h.domain_box)[3 + k]);
    w.line("domain_box", num_list(box));
  }
  return w.text;
}

}  // namespace tdem::scenario
