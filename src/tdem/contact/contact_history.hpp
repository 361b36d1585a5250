#pragma once
// What a contact remembers from one step to the next: the tangential spring, and the
// forces and spring energy of the previous step, so that dissipation is booked with the
// trapezoidal rule over each step (consistent with velocity Verlet to second order).
#include "tdem/core/vec.hpp"

namespace tdem {

template <int D>
struct ContactHistory {
  Vec<D> xi{};              ///< tangential spring displacement [m]
  Vec<D> spring_force{};    ///< tangential spring force on i, previous step [N]
  Vec<D> tangential_damping{};  ///< tangential dashpot force on i, previous step [N]
  double normal_damping = 0.0;  ///< normal dashpot force (repulsive > 0), previous step [N]
  double spring_energy = 0.0;   ///< tangential spring energy, previous step [J]

  bool active() const { return spring_energy != 0.0 || normal_damping != 0.0 || xi != Vec<D>{}; }
};

}  // namespace tdem
