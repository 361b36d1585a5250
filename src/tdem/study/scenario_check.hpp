#pragma once
// Everything a run checks before it creates its folder, without running a step: the loaded
// scenario (src/tdem/scenario: parse, values, particles, overlaps, walls, the explicit
// time-step limit) is built into its Simulation, set up on its initial contacts, and the
// thermal step is compared with the explicit limit of those contacts. `tdem check` prints
// the result; the fuzz target (tests/fuzz) runs it on every input.
#include "tdem/scenario/scenario.hpp"
#include "tdem/scenario/scenario_builder.hpp"

namespace tdem::study {

/// What a check found out about a valid scenario.
struct ScenarioCheck {
  scenario::TimeStepChoice step;  ///< the time step and its estimates (critical_dt: limit)
  bool thermal = false;           ///< temperatures are integrated
  bool substep = false;           ///< thermal.substep
  double thermal_step = 0.0;      ///< dt x thermal.interval [s]
  /// explicit limit min(m c / sum H) of the initial contacts [s]; inf without contacts
  double thermal_limit = 0.0;
  long initial_contacts = 0;  ///< particle-particle and particle-wall contacts at set-up
};

/// Builds and sets up the scenario's Simulation (one thread) and checks its thermal step:
/// throws InputError like run_scenario does before creating a run folder.
ScenarioCheck check_scenario_setup(const scenario::Scenario& sc);

/// Refuses a thermal step dt x interval above the explicit limit (without thermal.substep):
/// an InputError at thermal.interval naming the limit and the largest safe interval.
void check_thermal_step(const scenario::Scenario& sc, const scenario::TimeStepChoice& step,
                        double thermal_limit);

}  // namespace tdem::study
