#pragma once
// Law `hooke_hysteresis` (docs/MODEL.md §3b): the linear hysteretic spring of Walton & Braun
// (1986), as in Luding's and MercuryDPM's linear plastic laws and LIGGGHTS' hooke/hysteresis.
// Loading on k1 delta; unloading and reloading on k2 (delta - delta_0), with
// delta_0 = (1 - k1/k2) delta_max the overlap at which the unloaded contact carries no force;
// beyond delta_max the contact loads on k1 again. A normal impact returns e = sqrt(k1/k2) at
// every speed. The work k1 delta_max^2 (1 - k1/k2) / 2 that the spring does not give back is
// plastic work (booked as it happens, as delta_max grows). Tangential: the kernel's spring
// with the constant stiffness k_t; no viscous damping. History: delta_max.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "tdem/contact/contact_law.hpp"

namespace tdem {

struct HookeHysteresisLaw {
  static constexpr std::string_view kName = "hooke_hysteresis";
  static constexpr int kConstants = 5;
  static constexpr int kHistory = 1;  // delta_max [m]
  static constexpr bool kPlastic = true;
  enum : int { kK1, kK2, kKt };  // the keys, in this order
  static constexpr std::array<LawKey, 3> kKeys{{
      {"loading_stiffness", "N/m", "k1", 0.0, true},
      {"unloading_stiffness", "N/m", "k2", 0.0, true},
      // fallback -1: not given, and constants() takes 2/7 k1 (equal normal and tangential
      // periods of a sphere)
      {"tangential_stiffness", "N/m", "k_t", 0.0, false, std::numeric_limits<double>::infinity(),
       -1.0},
  }};
  // constants: k1, k2, k_t [N/m], 1 - k1/k2 [-], 1 / (2 k2) [m/N]
  enum : int { kCk1, kCk2, kCkt, kCPlastic, kCHalfCompliance };

  /// Relations between the keys' values (in kKeys order, NaN: not given): k2 >= k1. Returns
  /// the message and sets key, or returns empty.
  static std::string_view invalid_keys(const double* values, int& key) {
    if (values[kK2] < values[kK1]) {  // (false when either is NaN)
      key = kK2;
      return "expected unloading_stiffness >= loading_stiffness (e = sqrt(k1/k2) <= 1)";
    }
    return {};
  }

  /// values: k1, k2, k_t in kKeys order (k_t < 0: not given).
  static void constants(const PairParams&, const double* values, double* law) {
    const double k1 = values[kK1], k2 = values[kK2];
    law[kCk1] = k1;
    law[kCk2] = k2;
    law[kCkt] = values[kKt] >= 0.0 ? values[kKt] : 2.0 / 7.0 * k1;
    law[kCPlastic] = 1.0 - k1 / k2;
    law[kCHalfCompliance] = 0.5 / k2;
  }

  /// The contact radius of the overlap, a = sqrt(R* delta) (for conduction).
  template <int D>
  [[gnu::always_inline]] static void contact_radius(PairLane<D>& c, const PairConstants&) {
    c.a_c = std::sqrt(std::max(c.r_eff * c.delta, 0.0));  // 0 when apart
    c.aux = 0.0;
  }

  template <int D>
  [[gnu::always_inline]] static void normal(PairLane<D>& c, const PairConstants& q,
                                            double /*delta_dot*/, double /*dt*/) {
    const double k1 = q.law[kCk1], k2 = q.law[kCk2], plastic_ratio = q.law[kCPlastic];
    const double delta = c.delta;
    const double max_old = c.law_history[0];  // >= 0
    const double max_new = std::max(max_old, delta);
    // on the unloading line below delta_max; on it (= k1 delta) at delta = delta_max
    const double stretch = std::max(delta - plastic_ratio * max_new, 0.0);  // delta - delta_0
    const double f_elastic = k2 * stretch;
    c.f_n = f_elastic;
    c.f_elastic = f_elastic;
    c.f_nd = 0.0;
    // W_p(delta_max) = k1 delta_max^2 (1 - k1/k2) / 2, booked as delta_max grows (as a
    // product with max_new - max_old: exactly 0 while delta_max stays, with FMA contraction too)
    c.plastic = 0.5 * k1 * plastic_ratio * ((max_new - max_old) * (max_new + max_old));
    c.law_history[0] = max_new;
  }

  /// The constant k_t [N/m].
  [[gnu::always_inline]] static double tangential_stiffness(double, const PairConstants& q) {
    return q.law[kCkt];
  }

  /// The constant k_t, no dashpot.
  template <int D>
  [[gnu::always_inline]] static void tangential(PairLane<D>& c, const PairConstants& q) {
    c.s_t = tangential_stiffness(c.a_c, q);
    c.gamma_t = 0.0;
  }

  /// k2 (delta - delta_0)^2 / 2 = F_el^2 / (2 k2).
  template <int D>
  [[gnu::always_inline]] static void normal_energy(PairLane<D>& c, const PairConstants& q) {
    c.e_normal = q.law[kCHalfCompliance] * c.f_elastic * c.f_elastic;
  }

  /// Half a period on k1 and half on k2: pi/2 (sqrt(m*/k1) + sqrt(m*/k2)) [s].
  static double collision_time(double m_eff, double /*r_eff*/, double /*v0*/,
                               const PairConstants& q) {
    return 0.5 * std::numbers::pi *
           (std::sqrt(m_eff / q.law[kCk1]) + std::sqrt(m_eff / q.law[kCk2]));
  }
};

}  // namespace tdem
