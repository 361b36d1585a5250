#pragma once
// A validated Scenario -> a configured Simulation<2> or <3>, and the time-step choice
// (docs/MODEL.md §3: a safety fraction of the Rayleigh time, resolving Hertz collisions).
#include <string>

#include "tdem/scenario/scenario.hpp"
#include "tdem/sim/simulation.hpp"

namespace tdem::scenario {

/// Minimum number of steps per Hertz collision at the scenario's impact speed.
inline constexpr double kStepsPerCollision = 50.0;

/// Steps per Hertz collision below which an explicit dt is refused as unstable: the
/// velocity-Verlet limit of the stiffest (tangential) contact mode is near 3.5 steps per
/// collision, and several contacts on one particle lower it further.
inline constexpr double kMinStepsPerCollision = 10.0;

struct TimeStepChoice {
  double dt = 0.0;             ///< the step used [s]
  double rayleigh_time = 0.0;  ///< T_R of the smallest particle [s]
  double hertz_time = 0.0;     ///< t_c of the shortest collision at impact_speed [s]
  std::string collision_law;   ///< the contact law of that collision
  /// "Hertz" for hertz_mindlin, else the law's name: "<label> collision time" in messages
  std::string collision_label() const {
    return collision_law == "hertz_mindlin" ? "Hertz" : collision_law;
  }
  double dt_rayleigh = 0.0;  ///< dt_safety * T_R [s]
  double dt_hertz = 0.0;     ///< t_c / kStepsPerCollision [s]
  /// the stable limit of an explicit dt, min(T_R, t_c / kMinStepsPerCollision) [s]
  double critical_dt = 0.0;
  bool explicit_dt = false;  ///< dt was given in the scenario
  std::string limited_by;    ///< "explicit", "rayleigh" or "hertz"
};

/// Particle mass [kg] of radius r [m] under the scenario's mass model.
double particle_mass(const ScenarioConfig& cfg, const Material& m, double radius);

/// Both estimates and the chosen step: dt = min(dt_safety T_R, t_c / 50) unless explicit.
/// t_c is the shortest Hertz collision at impact_speed among the smallest particle of each
/// material with the smallest of every other (and with every wall material).
TimeStepChoice choose_time_step(const Scenario& s);

/// The scenario's materials and material pairs as a finalized table. With `contact`, its
/// friction and rolling friction replace those of every material and every pair (a fill
/// stage's packing-preparation override).
MaterialTable material_table(const ScenarioConfig& cfg,
                             const StageContactOverride* contact = nullptr);

/// Fills an empty Simulation (materials finalized, walls, particles, params). Call
/// sim.setup() afterwards. D must equal s.config.dimension().
template <int D>
void build_simulation(const Scenario& s, const TimeStepChoice& step, Simulation<D>& sim);

}  // namespace tdem::scenario
