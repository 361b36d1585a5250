#pragma once
// Time-step estimates (docs/MODEL.md §3): Rayleigh time and Hertz collision time.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "tdem/state/material.hpp"

namespace tdem {

/// Rayleigh time T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766) [s] for radius R [m].
inline double rayleigh_time(const Material& m, double radius) {
  return std::numbers::pi * radius * std::sqrt(m.density / m.shear_modulus()) /
         (0.1631 * m.poisson_ratio + 0.8766);
}

/// Hertz contact duration of an elastic collision,
/// t_c = 2.87 (m*^2 / (R* E*^2 v0))^(1/5) [s], for m* [kg], R* [m], E* [Pa], v0 [m/s].
inline double hertz_collision_time(double m_eff, double r_eff, double e_star, double v0) {
  return 2.87 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * v0), 0.2);
}

}  // namespace tdem

namespace tdem {

/// The engine's step rule: a safety fraction of the Rayleigh time of the smallest
/// particle, and at least `steps_per_collision` steps per Hertz collision of the two
/// smallest particles at impact speed v0 [m/s]. Returns the step [s].
inline double recommended_time_step(const Material& m, double r_min, double safety, double v0,
                                    double e_star, double mass_min,
                                    double steps_per_collision = 50.0) {
  const double t_r = rayleigh_time(m, r_min);
  const double t_c = hertz_collision_time(0.5 * mass_min, 0.5 * r_min, e_star, v0);
  return std::min(safety * t_r, t_c / steps_per_collision);
}

}  // namespace tdem
