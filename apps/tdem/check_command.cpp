// `tdem check [SCENARIO.toml]`: everything `tdem run` checks before it creates a run
// folder (the scenario, its particles, overlaps and walls, the explicit time-step limit,
// the thermal stability of the initial contacts), without running and without writing
// anything. Prints a short summary and exits 0, or the one-line error and exits 2
// (docs/INPUT.md, "Checking a scenario").
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "tdem/core/error.hpp"
#include "tdem/scenario/default_scenario.hpp"
#include "tdem/scenario/scenario_loader.hpp"
#include "tdem/study/scenario_check.hpp"

namespace tdem::app {

namespace {

std::string plural(std::size_t n, const char* one, const char* many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

std::string wall_list(const scenario::ScenarioConfig& cfg) {
  std::string out;
  for (const auto& w : cfg.walls) {
    out += out.empty() ? "" : ", ";
    out += fmt::format("{} ({}{})", w.name, geometry_name(w.kind),
                       w.mass > 0.0 ? fmt::format(", free, {:.4g} kg", w.mass) : "");
  }
  return out.empty() ? "none" : out;
}

std::string stage_list(const scenario::ScenarioConfig& cfg) {
  std::string out;
  for (const StageConfig& st : cfg.stages) {
    out += out.empty() ? "" : ", ";
    out += fmt::format("{} ({}{})", st.name, stage_kind_name(st.kind),
                       st.duration > 0.0 ? fmt::format(", {:.4g} s", st.duration) : "");
  }
  return out;
}

std::string time_step_line(const scenario::ScenarioConfig& cfg,
                           const scenario::TimeStepChoice& step) {
  const std::string origin =
      step.explicit_dt ? "given"
      : step.limited_by == "hertz"
          ? fmt::format("automatic, {} collision time / 50", step.collision_label())
          : fmt::format("automatic, dt_safety {} x Rayleigh time", cfg.simulation.dt_safety);
  // (no Rayleigh time when no particle is on the Hertz-Mindlin law)
  const std::string rayleigh = std::isfinite(step.rayleigh_time)
                                   ? fmt::format("T_R = {:.4g} s, ", step.rayleigh_time)
                                   : std::string();
  return fmt::format(
      "time step dt = {:.4g} s ({}); stable limit {:.4g} s = min({}t_c / {:.0f} = {:.4g} s at "
      "impact_speed {:.4g} m/s), dt / limit = {:.3g}",
      step.dt, origin, step.critical_dt, rayleigh, scenario::kMinStepsPerCollision,
      step.hertz_time / scenario::kMinStepsPerCollision, cfg.simulation.impact_speed,
      step.dt / step.critical_dt);
}

std::string thermal_line(const study::ScenarioCheck& c) {
  if (!c.thermal) return "thermal: off";
  const std::string limit = std::isfinite(c.thermal_limit)
                                ? fmt::format("{:.4g} s", c.thermal_limit)
                                : std::string("none (no conducting contact)");
  return fmt::format("thermal step {:.4g} s; explicit limit of the initial contacts {}{}",
                     c.thermal_step, limit,
                     c.substep && c.thermal_step > c.thermal_limit ? " (sub-stepped)" : "");
}

int check(const std::string& file) {
  const std::string label = file.empty() ? std::string(scenario::kDefaultScenarioName) : file;
  const scenario::Scenario sc =
      file.empty() ? scenario::load_scenario_text(scenario::default_scenario_toml(), label, ".")
                   : scenario::load_scenario_file(file);
  const study::ScenarioCheck c = study::check_scenario_setup(sc);
  const auto& cfg = sc.config;
  std::string materials;
  for (const auto& m : cfg.materials) materials += (materials.empty() ? "" : ", ") + m.name;
  std::cout << fmt::format("{}: ok, ready to run\n", label)
            << fmt::format(
                   "  {}D, {} in {}, {} at set-up\n", cfg.dimension(),
                   plural(sc.particles.size(), "particle", "particles"),
                   plural(cfg.particle_blocks.size(), "block", "blocks"),
                   plural(static_cast<std::size_t>(c.initial_contacts), "contact", "contacts"))
            << fmt::format("  materials: {}\n", materials)
            << fmt::format("  walls: {}\n", wall_list(cfg))
            << fmt::format("  stages: {}\n", stage_list(cfg)) << "  " << time_step_line(cfg, c.step)
            << "\n"
            << "  " << thermal_line(c) << "\n";
  for (const auto& w : sc.warnings) std::cout << "  warning: " << w << "\n";
  return kExitOk;
}

}  // namespace

void add_check_command(CLI::App& app, int& exit_code) {
  auto file = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "check",
      "Check a scenario as `tdem run` would before it starts (the embedded default when no "
      "file is given), without running or writing anything");
  sub->add_option("scenario", *file, "scenario file (TOML, see docs/INPUT.md)");
  sub->callback([file, &exit_code] { exit_code = check(*file); });
}

}  // namespace tdem::app
