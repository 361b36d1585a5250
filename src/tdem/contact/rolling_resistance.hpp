#pragma once
// Rolling resistance (docs/MODEL.md §3): a constant torque mu_r R* F_n against the relative
// spin, on top of any contact law (the reference kernels add it after the law).
#include <algorithm>

#include "tdem/core/vec.hpp"

namespace tdem {

/// What a contact needs for its rolling torque.
template <int D>
struct RollingInput {
  Spin<D> w_rel{};     ///< w_i - w_j [rad/s]
  double i_eff = 0.0;  ///< 1 / (1/I_i + 1/I_j) [kg m^2]: caps the torque
};

template <int D>
struct RollingTorque {
  Spin<D> tau{};      ///< torque on i [N m]; j receives -tau
  double work = 0.0;  ///< energy it removes in the step [J]
};

/// The constant torque mu_r R* F_n [N m] against the relative spin, but never more than
/// stops it within the step dt [s] (a larger torque would reverse it and chatter, feeding
/// energy in).
template <int D>
inline RollingTorque<D> rolling_torque(const RollingInput<D>& in, double mu_r, double r_eff,
                                       double f_n, double dt) {
  const double w_len = spin_norm(in.w_rel);
  if (!(mu_r > 0.0 && w_len > 0.0 && dt > 0.0)) return {};
  const double torque = std::min(mu_r * r_eff * f_n, 0.5 * in.i_eff * w_len / dt);
  const auto tau = (-torque / w_len) * in.w_rel;
  return {tau, -spin_dot(tau, in.w_rel) * dt};
}

}  // namespace tdem
