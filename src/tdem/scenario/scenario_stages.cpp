#include "tdem/scenario/scenario_stages.hpp"

#include <fmt/format.h>

#include <string_view>

#include "tdem/scenario/scenario_sections.hpp"

namespace tdem::scenario {

const char* stage_type_name(StageKind kind) { return stage_kind_name(kind); }

StageConfig implicit_run_stage(double duration) {
  StageConfig s;
  s.kind = StageKind::run;
  s.name = "run";
  s.duration = duration;
  return s;
}

double coupled_time(const ScenarioConfig& cfg) {
  double t = 0.0;
  for (const StageConfig& s : cfg.stages)
    if (s.kind != StageKind::relax) t += s.duration;
  return t;
}

const StageConfig* last_relax_stage(const ScenarioConfig& cfg) {
  const StageConfig* last = nullptr;
  for (const StageConfig& s : cfg.stages)
    if (s.kind == StageKind::relax) last = &s;
  return last;
}

namespace {

constexpr unsigned kFill = 1, kImpact = 2, kRelax = 4, kRun = 8;

unsigned kind_bit(StageKind k) {
  switch (k) {
    case StageKind::fill:
      return kFill;
    case StageKind::impact:
      return kImpact;
    case StageKind::relax:
      return kRelax;
    case StageKind::run:
      return kRun;
  }
  return kRun;
}

struct StageKey {
  std::string_view key;
  unsigned kinds;  // stage types that read it
};

// Keys that belong to some stage types only; the others refuse them by name.
constexpr StageKey kStageKeys[] = {
    {"kinetic_energy_per_particle", kFill | kImpact},
    {"quiet_speed", kFill | kImpact},
    {"check_interval", kFill | kImpact | kRun},
    {"mode", kFill},
    {"target_solid_fraction", kFill},
    {"growth_rate", kFill},
    {"measure_box", kFill},
    {"hammer", kImpact},
    {"hammer_mass", kImpact},
    {"hammer_speed", kImpact},
    {"hammer_gap", kImpact},
    {"hold_hammer", kImpact},
    {"friction", kFill},
    {"rolling_friction", kFill},
    {"solver", kRelax},
    {"first_step", kRelax},
    {"step_growth", kRelax},
    {"max_step", kRelax},
    {"samples_per_decade", kRelax},
    {"first_sample", kRelax},
    {"reequilibrate_threshold", kRelax},
    {"reequilibrate_steps", kRelax},
};

void refuse_foreign_keys(TableReader& r, StageKind kind) {
  for (const StageKey& k : kStageKeys) {
    if ((k.kinds & kind_bit(kind)) || !r.has(k.key)) continue;
    std::string types;
    for (StageKind other : {StageKind::fill, StageKind::impact, StageKind::relax, StageKind::run})
      if (k.kinds & kind_bit(other))
        types += fmt::format("{}\"{}\"", types.empty() ? "" : " or ", stage_type_name(other));
    r.fail(k.key, fmt::format("is only used in stages of type {}, not \"{}\"", types,
                              stage_type_name(kind)));
  }
}

std::string stage_name(TableReader& r, const ScenarioConfig& cfg, StageKind kind) {
  auto taken = [&](const std::string& n) -> const StageConfig* {
    for (const StageConfig& s : cfg.stages)
      if (s.name == n) return &s;
    return nullptr;
  };
  std::string fallback = stage_type_name(kind);
  for (int k = 2; taken(fallback); ++k) fallback = fmt::format("{}{}", stage_type_name(kind), k);
  const std::string name = r.string("name", fallback);
  if (!is_plain_name(name))
    r.fail("name", fmt::format("\"{}\" may only contain letters, digits, '_', '-' and '.'", name));
  if (const StageConfig* s = taken(name))
    r.fail("name", fmt::format("stage \"{}\" is already defined at line {}", name, s->line));
  return name;
}

void read_quiet(TableReader& r, StageConfig& s) {
  if (r.has("kinetic_energy_per_particle") && r.has("quiet_speed"))
    r.fail("quiet_speed", "give either kinetic_energy_per_particle or quiet_speed, not both");
  s.kinetic_energy_per_particle =
      r.optional_number("kinetic_energy_per_particle", Range::positive("kinetic energy"));
  s.quiet_speed = r.number("quiet_speed", s.quiet_speed, Range::positive("quiet_speed"));
}

void read_fill(TableReader& r, const ScenarioConfig& cfg, StageConfig& s,
               StageContactOverride& contact) {
  const int dim = cfg.dimension();
  contact.friction = r.optional_number("friction", Range::non_negative("mu"));
  contact.rolling_friction = r.optional_number("rolling_friction", Range::non_negative("mu_r"));
  const std::string mode = r.choice("mode", "settle", {"settle", "grow"});
  s.fill_mode = mode == "grow" ? FillMode::grow : FillMode::settle;
  if (s.fill_mode == FillMode::grow) {
    s.target_solid_fraction =
        r.required_number("target_solid_fraction", Range::open(0.0, 1.0, "fraction"));
    s.growth_rate = r.number("growth_rate", s.growth_rate, Range::positive("growth_rate"));
  } else {
    for (const char* key : {"target_solid_fraction", "growth_rate"})
      if (r.has(key)) r.fail(key, "is only used with mode = \"grow\"");
  }
  if (r.has("measure_box")) {
    const auto box = r.number_list("measure_box", Range::any("measure_box"));
    if (static_cast<int>(box.size()) != 2 * dim)
      r.fail("measure_box",
             fmt::format("expected {} numbers [{}], got {}", 2 * dim,
                         dim == 2 ? "xmin, ymin, xmax, ymax" : "xmin, ymin, zmin, xmax, ymax, zmax",
                         box.size()));
    std::array<double, 6> b{};
    for (int d = 0; d < dim; ++d) {
      b[d] = box[d];
      b[3 + d] = box[dim + d];
      if (!(b[3 + d] > b[d]))
        r.fail("measure_box", fmt::format("the maximum must exceed the minimum in every "
                                          "component (axis {}: {} <= {})",
                                          d, b[3 + d], b[d]));
    }
    s.measure_box = b;
  }
}

void read_impact(TableReader& r, const ScenarioConfig& cfg, StageConfig& s) {
  s.hammer = r.required_string("hammer");
  const WallConfig* wall = nullptr;
  std::string names;
  for (const WallConfig& w : cfg.walls) {
    if (w.name == s.hammer) wall = &w;
    names += (names.empty() ? "" : ", ") + w.name;
  }
  if (!wall)
    r.fail("hammer", fmt::format("no wall is named \"{}\"; defined walls: {}", s.hammer,
                                 names.empty() ? "(none)" : names));
  if (wall->kind != WallKind::plane)
    r.fail("hammer", fmt::format("wall \"{}\" (line {}) is a cylinder; the hammer must be a "
                                 "plane wall",
                                 s.hammer, wall->line));
  if (wall->mass > 0.0) {
    s.hammer_mass = r.number("hammer_mass", wall->mass, Range::positive("M"));
  } else {
    if (!r.has("hammer_mass"))
      r.fail("hammer_mass", fmt::format("is required (the hammer's mass M [kg]) because wall "
                                        "\"{}\" has no mass",
                                        s.hammer));
    s.hammer_mass = r.required_number("hammer_mass", Range::positive("M"));
  }
  s.hammer_speed = r.required_number("hammer_speed", Range::non_negative("v0"));
  s.hammer_gap = r.number("hammer_gap", 0.0, Range::non_negative("gap"));
  s.hold_hammer = r.boolean("hold_hammer", false);
}

void read_relax(TableReader& r, const ScenarioConfig& cfg, StageConfig& s) {
  if (!cfg.thermal.enabled)
    r.fail("type", "a relax stage moves heat only; it needs thermal.enabled = true");
  const std::string solver = r.choice("solver", "implicit", {"implicit", "explicit"});
  s.solver = solver == "explicit" ? RelaxSolver::explicit_euler : RelaxSolver::implicit;
  if (s.solver == RelaxSolver::implicit) {
    s.first_step = r.number("first_step", 0.0, Range::non_negative("first_step"));
    s.step_growth = r.number("step_growth", s.step_growth, Range::closed(1.0, 10.0, "growth"));
    s.max_step = r.number("max_step", 0.0, Range::non_negative("max_step"));
  } else {
    for (const char* key : {"first_step", "step_growth", "max_step"})
      if (r.has(key))
        r.fail(key,
               "is only used with solver = \"implicit\" (the explicit solver takes a "
               "stable fraction of the limit)");
  }
  s.samples_per_decade = r.number("samples_per_decade", s.samples_per_decade,
                                  Range::left_open(0.0, 1000.0, "samples_per_decade"));
  s.first_sample = r.number("first_sample", 0.0, Range::non_negative("first_sample"));
  if (s.first_sample >= s.duration)
    r.fail("first_sample", fmt::format("{} s is out of range; expected first_sample < duration "
                                       "= {} s",
                                       s.first_sample, s.duration));
  s.reequilibrate_threshold =
      r.number("reequilibrate_threshold", 0.0, Range::non_negative("threshold"));
  if (s.reequilibrate_threshold > 0.0 && !cfg.thermal.thermal_expansion)
    r.fail("reequilibrate_threshold",
           "re-equilibration follows thermal expansion; it needs thermal.thermal_expansion = "
           "true");
  s.reequilibrate_steps = r.integer("reequilibrate_steps", s.reequilibrate_steps, 1, 1'000'000'000);
}

}  // namespace

StageConfig read_stage(TableReader& r, const ScenarioConfig& cfg, StageContactOverride& contact) {
  contact = StageContactOverride{};
  StageConfig s;
  s.line = r.line();
  if (!r.has("type"))
    r.fail("type", "is required: one of \"fill\", \"impact\", \"relax\", \"run\"");
  const std::string type = r.choice("type", "run", {"fill", "impact", "relax", "run"});
  s.kind = type == "fill"     ? StageKind::fill
           : type == "impact" ? StageKind::impact
           : type == "relax"  ? StageKind::relax
                              : StageKind::run;
  refuse_foreign_keys(r, s.kind);
  s.name = stage_name(r, cfg, s.kind);
  if (s.kind == StageKind::run || s.kind == StageKind::relax) {
    s.duration = r.required_number("duration", Range::positive("duration"));
  } else {
    s.duration = r.number("duration", 0.0, Range::non_negative("duration"));  // cap, 0 = none
  }
  if (s.kind != StageKind::relax) {
    s.check_interval =
        r.number("check_interval", s.check_interval, Range::positive("check_interval"));
    if (const auto& dt = cfg.simulation.dt; dt && s.duration / *dt > 1e12)
      r.fail("duration", fmt::format("{} s would take {:.3g} steps of dt = {} s; expected at "
                                     "most 1e12 steps",
                                     s.duration, s.duration / *dt, *dt));
  }
  switch (s.kind) {
    case StageKind::fill:
      read_quiet(r, s);
      read_fill(r, cfg, s, contact);
      break;
    case StageKind::impact:
      read_quiet(r, s);
      read_impact(r, cfg, s);
      break;
    case StageKind::relax:
      read_relax(r, cfg, s);
      break;
    case StageKind::run:
      break;
  }
  return s;
}

ProbeConfig read_probe(TableReader& r, const ScenarioConfig& cfg) {
  const int dim = cfg.dimension();
  ProbeConfig p;
  p.line = r.line();
  p.name = r.string("name", fmt::format("probe{}", cfg.probes.size()));
  if (!is_plain_name(p.name))
    r.fail("name",
           fmt::format("\"{}\" may only contain letters, digits, '_', '-' and '.'", p.name));
  for (const ProbeConfig& q : cfg.probes)
    if (q.name == p.name)
      r.fail("name", fmt::format("probe \"{}\" is already defined at line {}", p.name, q.line));
  const bool has_point = r.has("point");
  const bool has_box = r.has("box_min") || r.has("box_max");
  if (has_point == has_box)
    r.fail("point", has_box ? "give either point or box_min and box_max, not both"
                            : "is required: give point = [x, y(, z)] or box_min and box_max");
  if (has_point) {
    p.point = r.required_vector("point", dim);
    return p;
  }
  p.box = true;
  p.box_min = r.required_vector("box_min", dim);
  p.box_max = r.required_vector("box_max", dim);
  for (int d = 0; d < dim; ++d)
    if (!(p.box_max[d] > p.box_min[d]))
      r.fail("box_max", fmt::format("must exceed box_min in every component (axis {}: {} <= {})", d,
                                    p.box_max[d], p.box_min[d]));
  return p;
}

}  // namespace tdem::scenario
