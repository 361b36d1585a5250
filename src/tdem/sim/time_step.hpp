#pragma once
// Time-step estimates (MODEL.md §3): Rayleigh time and Hertz collision time.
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
