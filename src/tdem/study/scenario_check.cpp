#include "tdem/study/scenario_check.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "tdem/core/error.hpp"
#include "tdem/sim/simulation.hpp"

namespace tdem::study {

void check_thermal_step(const scenario::Scenario& sc, const scenario::TimeStepChoice& step,
                        double thermal_limit) {
  const auto& cfg = sc.config;
  const double thermal_dt = step.dt * cfg.thermal.interval;
  if (!cfg.thermal.enabled || cfg.thermal.substep || !(thermal_dt > thermal_limit)) return;
  throw InputError(cfg.file, cfg.thermal.interval_line, "thermal.interval",
                   fmt::format("the thermal step dt x interval = {:.4g} s exceeds the explicit "
                               "stability limit min(m c / sum H) = {:.4g} s of the initial "
                               "contacts; lower thermal.interval (at most {}) or dt, or set "
                               "thermal.substep = true",
                               thermal_dt, thermal_limit,
                               std::max(0L, static_cast<long>(thermal_limit / step.dt))));
}

namespace {

template <int D>
ScenarioCheck check_in(const scenario::Scenario& sc) {
  ScenarioCheck out;
  out.step = scenario::choose_time_step(sc);
  Simulation<D> sim;
  scenario::build_simulation<D>(sc, out.step, sim);
  sim.params.threads = 1;
  sim.setup();
  out.thermal = sim.params.thermal;
  out.substep = sim.params.thermal_substep;
  out.thermal_step = out.step.dt * sc.config.thermal.interval;
  out.thermal_limit = sim.thermal_step_limit();
  out.initial_contacts = sim.stats().particle_contacts + sim.stats().wall_contacts;
  check_thermal_step(sc, out.step, out.thermal_limit);
  return out;
}

}  // namespace

ScenarioCheck check_scenario_setup(const scenario::Scenario& sc) {
  return sc.config.dimension() == 2 ? check_in<2>(sc) : check_in<3>(sc);
}

}  // namespace tdem::study
