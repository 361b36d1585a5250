#pragma once
// Small scenes shared by the verification cases and the tests.
#include "tdem/sim/simulation.hpp"

namespace tdem::validation {

/// A material with the mechanical constants given and iron-like thermal ones.
Material make_material(const std::string& name, double youngs_modulus, double poisson_ratio,
                       double density, double restitution, double friction);

/// Adds an axis-aligned box of frictionless, elastic (or given-material) walls.
template <int D>
void add_box_walls(Simulation<D>& sim, const Vec<D>& lo, const Vec<D>& hi, int material);

/// A sphere sliding on a plane with speed v0 and no spin (docs/MODEL.md §7.4), run until it rolls.
struct SlidingResult {
  double v0 = 0.0;             ///< initial speed [m/s]
  double v_final = 0.0;        ///< final centre speed [m/s]
  double spin_speed = 0.0;     ///< final omega R [m/s]
  double mass = 0.0;           ///< [kg]
  double heat_particle = 0.0;  ///< frictional heat in the sphere [J]
  double heat_wall = 0.0;      ///< frictional heat in the plane [J]
};
SlidingResult run_sliding_sphere();

/// A dilute elastic, frictionless gas of n particles in a box at solid fraction `fraction`,
/// speeds about 1 m/s (docs/MODEL.md §7.2). Returns the simulation, set up, with dt = 0 (the
/// caller sets the step).
template <int D>
Simulation<D> make_elastic_gas(int n, double fraction, unsigned seed);

}  // namespace tdem::validation
