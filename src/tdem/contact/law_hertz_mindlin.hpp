#pragma once
// Law `hertz_mindlin` (docs/MODEL.md §3): the Hertz normal spring with viscous damping
// calibrated to the restitution coefficient, and a Mindlin tangential spring whose stiffness
// follows the contact radius, s_t = 8 G* a. No history of its own (the spring is the
// kernel's), no plastic work.
#include <algorithm>
#include <array>
#include <cmath>

#include "tdem/contact/contact_law.hpp"
#include "tdem/sim/time_step.hpp"

namespace tdem {

struct HertzMindlinLaw {
  static constexpr std::string_view kName = "hertz_mindlin";
  static constexpr int kConstants = 4;
  static constexpr int kHistory = 0;
  static constexpr bool kPlastic = false;
  static constexpr std::array<LawKey, 0> kKeys{};  // E, nu, e of the material
  // constants: 2 E* [Pa], 8 G* [Pa], and the dashpots' c_n, c_t: gamma = c sqrt(a m*),
  // c_n = -2 sqrt(5/6) beta sqrt(2 E*), c_t = -2 sqrt(5/6) beta sqrt(8 G*)
  enum : int { kE2, kG8, kCn, kCt };

  static std::string_view invalid_keys(const double*, int&) { return {}; }

  static void constants(const PairParams& p, const double* /*values*/, double* law) {
    constexpr double kDampFactor = -1.8257418583505538;  // -2 sqrt(5/6)
    law[kE2] = 2.0 * p.e_star;
    law[kG8] = 8.0 * p.g_star;
    law[kCn] = kDampFactor * p.beta * std::sqrt(2.0 * p.e_star);
    law[kCt] = kDampFactor * p.beta * std::sqrt(8.0 * p.g_star);
  }

  /// a = sqrt(R* delta); aux = sqrt(a m*), the dashpots' common factor.
  template <int D>
  [[gnu::always_inline]] static void contact_radius(PairLane<D>& c, const PairConstants&) {
    c.a_c = std::sqrt(std::max(c.r_eff * c.delta, 0.0));  // 0 when apart: every lane finite
    c.aux = std::sqrt(c.a_c * c.m_eff);
  }

  /// F_n = 4/3 E* sqrt(R*) delta^1.5 + gamma_n d(delta)/dt, clamped at 0 (no attraction).
  template <int D>
  [[gnu::always_inline]] static void normal(PairLane<D>& c, const PairConstants& q,
                                            double delta_dot, double /*dt*/) {
    const double s_n = q.law[kE2] * c.a_c, gamma_n = q.law[kCn] * c.aux;
    const double f_elastic = (2.0 / 3.0) * s_n * c.delta;
    const double f_n = std::max(f_elastic + gamma_n * delta_dot, 0.0);
    c.f_n = f_n;
    c.f_elastic = f_elastic;
    c.f_nd = f_n - f_elastic;  // the dashpot force actually applied (after the clamp)
    c.plastic = 0.0;
  }

  /// s_t = 8 G* a [N/m] at contact radius a [m].
  [[gnu::always_inline]] static double tangential_stiffness(double a, const PairConstants& q) {
    return q.law[kG8] * a;
  }

  /// s_t = 8 G* a, gamma_t = c_t sqrt(a m*).
  template <int D>
  [[gnu::always_inline]] static void tangential(PairLane<D>& c, const PairConstants& q) {
    c.s_t = tangential_stiffness(c.a_c, q);
    c.gamma_t = q.law[kCt] * c.aux;
  }

  /// 2/5 F_el delta = 8/15 E* sqrt(R*) delta^2.5.
  template <int D>
  [[gnu::always_inline]] static void normal_energy(PairLane<D>& c, const PairConstants&) {
    c.e_normal = 0.4 * c.f_elastic * c.delta;
  }

  static double collision_time(double m_eff, double r_eff, double v0, const PairConstants& q) {
    return hertz_collision_time(m_eff, r_eff, 0.5 * q.law[kE2], v0);
  }
};

}  // namespace tdem
