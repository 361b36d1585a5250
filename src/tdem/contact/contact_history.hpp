#pragma once
// What a contact remembers from one step to the next: the tangential spring, and the
// forces and spring energy of the previous step, so that dissipation is booked with the
// trapezoidal rule over each step (consistent with velocity Verlet to second order).
//
// Compact layout (8 doubles in 3D, one cache line): the previous step's spring force and
// spring energy are not stored but follow from the spring and the tangential stiffness of
// that step, f_s = -s_t xi and E_s = s_t |xi|^2 / 2 (the same arithmetic that produced them).
#include "tdem/core/vec.hpp"

namespace tdem {

template <int D>
struct ContactHistory {
  Vec<D> xi{};              ///< tangential spring displacement [m]
  double stiffness = 0.0;   ///< tangential stiffness s_t of the previous step [N/m]
  Vec<D> tangential_damping{};  ///< tangential dashpot force on i, previous step [N]
  double normal_damping = 0.0;  ///< normal dashpot force (repulsive > 0), previous step [N]

  /// Tangential spring force on i of the previous step [N].
  Vec<D> spring_force() const { return -stiffness * xi; }
  /// Tangential spring energy of the previous step [J].
  double spring_energy() const { return 0.5 * stiffness * norm2(xi); }

  bool active() const { return normal_damping != 0.0 || xi != Vec<D>{}; }
};

}  // namespace tdem
