#pragma once
// A test oracle: the Hertz–Mindlin contact law with viscous damping, rolling resistance,
// conduction and frictional heat (docs/MODEL.md §3–4) written out plainly, one contact at a
// time, with the textbook's branches and vectors, independently of the engine's law stages
// (src/tdem/contact/law_hertz_mindlin.hpp and src/tdem/sim/pair_chunk.hpp). The engine's
// kernels are tested against it (tests/unit/test_pair_kernel.cpp, test_contact_law.cpp).
#include <algorithm>
#include <cmath>

#include "tdem/contact/contact_history.hpp"
#include "tdem/contact/contact_law.hpp"
#include "tdem/core/vec.hpp"
#include "tdem/state/material.hpp"

namespace tdem {

/// What the oracle's contact remembers: the tangential spring, the tangential stiffness of
/// the previous step (the engine keeps the contact radius instead) and the dashpot forces.
template <int D>
struct OracleHistory {
  Vec<D> xi{};                  ///< tangential spring displacement [m]
  double stiffness = 0.0;       ///< s_t of the previous step [N/m]
  Vec<D> tangential_damping{};  ///< [N]
  double normal_damping = 0.0;  ///< [N]
  Vec<D> spring_force() const { return -stiffness * xi; }             ///< [N]
  double spring_energy() const { return 0.5 * stiffness * norm2(xi); }  ///< [J]
};

/// Geometry and kinematics of one contact, as seen from body i towards body j.
template <int D>
struct ContactInput {
  Vec<D> n;          ///< unit normal from i to j [-]
  double delta;      ///< overlap R_i + R_j - d [m], > 0
  double r_i, r_j;   ///< radii (lever arms) [m]; r_j = 0 for a wall
  double r_eff;      ///< R* [m]
  double m_eff;      ///< m* [kg]
  Vec<D> v_rel;      ///< v_i - v_j [m/s]
  Spin<D> w_i, w_j;  ///< spins [rad/s]
  /// effective moment of inertia of the relative rotation, 1/(1/I_i + 1/I_j) [kg m^2]; it
  /// caps the rolling torque so that one step cannot reverse the relative spin
  double i_eff = 0.0;
};

/// What one evaluation produces.
template <int D>
struct ContactOutput {
  Vec<D> force;         ///< force on i [N]; j receives -force
  Spin<D> torque_i;     ///< torque on i [N m]
  Spin<D> torque_j;     ///< torque on j [N m]
  double conductance;   ///< H = 2 k_ij a [W/K]
  double slip_heat;     ///< energy removed by Coulomb slip in this step [J]
  double damping_work;  ///< energy removed by viscous damping in this step [J]
  /// tangential work not stored in the spring during stick: the incremental Mindlin spring
  /// gains or loses energy when its stiffness changes with the contact radius [J]
  double stiffness_work;
  double rolling_work;    ///< energy removed by rolling resistance in this step [J]
  double elastic_energy;  ///< stored normal + tangential elastic energy after the step [J]
  double normal_force;    ///< F_n >= 0 [N]
};

/// Tangential relative velocity of the contact points [m/s].
template <int D>
inline Vec<D> tangential_velocity(const ContactInput<D>& in) {
  const Vec<D> v_c = in.v_rel + cross(in.r_i * in.w_i + in.r_j * in.w_j, in.n);
  return v_c - dot(v_c, in.n) * in.n;
}

/// Per-pair constants of the damping, derived once per material pair (the kernel hoists them
/// when every particle has one material): gamma_n = c_n sqrt(a m*), gamma_t = c_t sqrt(a m*).
struct DampingConstants {
  double c_n = 0.0;  ///< -2 sqrt(5/6) beta sqrt(2 E*)
  double c_t = 0.0;  ///< -2 sqrt(5/6) beta sqrt(8 G*)
  static DampingConstants of(const PairParams& p) {
    constexpr double kDampFactor = -1.8257418583505538;  // -2 sqrt(5/6)
    return {kDampFactor * p.beta * std::sqrt(2.0 * p.e_star),
            kDampFactor * p.beta * std::sqrt(8.0 * p.g_star)};
  }
};

/// Evaluates the contact and advances its history `h` by one step dt [s]. Dissipation is
/// booked over the step with the trapezoidal rule: half from the previous step's forces,
/// half from this step's, both times this step's relative displacement.
template <int D>
[[gnu::always_inline]] inline ContactOutput<D> evaluate_contact(const ContactInput<D>& in,
                                                                const PairParams& p,
                                                                const DampingConstants& dc,
                                                                const ContactOptions& opt,
                                                                OracleHistory<D>& h, double dt) {
  // the previous step's spring force and energy, before the spring moves on
  const Vec<D> spring_force_old = h.spring_force();
  const double spring_energy_old = h.spring_energy();
  Vec<D>& xi = h.xi;
  ContactOutput<D> out{};
  const Vec<D>& n = in.n;
  const double a = std::sqrt(in.r_eff * in.delta);  // contact radius [m]
  const double s_n = 2.0 * p.e_star * a;            // normal stiffness [N/m]
  const double s_t = 8.0 * p.g_star * a;            // tangential stiffness [N/m]
  // gamma = -2 sqrt(5/6) beta sqrt(s m*), with s_n = 2 E* a and s_t = 8 G* a
  const double sqrt_am = std::sqrt(a * in.m_eff);
  const double gamma_n = dc.c_n * sqrt_am;
  const double gamma_t = dc.c_t * sqrt_am;

  // Normal: Hertz spring plus dashpot, no attraction.
  const double delta_dot = dot(in.v_rel, n);              // > 0 while approaching
  const double f_elastic = (2.0 / 3.0) * s_n * in.delta;  // = 4/3 E* sqrt(R*) delta^1.5
  double f_n = f_elastic + gamma_n * delta_dot;
  if (f_n < 0.0) f_n = 0.0;
  out.normal_force = f_n;
  const double f_nd = f_n - f_elastic;  // dashpot force actually applied (after the clamp)
  out.damping_work = 0.5 * (h.normal_damping + f_nd) * delta_dot * dt;

  // Tangential: relative velocity of the contact points, spring kept in the tangent plane.
  const Vec<D> v_t = tangential_velocity(in);
  const double xi_len2_old = norm2(xi);
  xi -= dot(xi, n) * n;
  if (const double len2 = norm2(xi); len2 > 0.0) xi *= std::sqrt(xi_len2_old / len2);
  xi += v_t * dt;

  const double f_max = p.friction * f_n;
  Vec<D> f_spring = -s_t * xi;
  const double f_spring_len2 = norm2(f_spring);
  Vec<D> f_t;
  bool sliding = false;
  if (f_spring_len2 > f_max * f_max) {
    // Gross slip: the spring is cut back to the Coulomb limit and the dashpot is idle.
    const double f_spring_len = std::sqrt(f_spring_len2);
    const double scale = f_spring_len > 0.0 ? f_max / f_spring_len : 0.0;
    xi *= scale;
    f_spring *= scale;
    f_t = f_spring;
    sliding = true;
  } else {
    // Stick: spring plus dashpot, the total still bounded by Coulomb.
    f_t = f_spring - gamma_t * v_t;
    if (const double f_t_len2 = norm2(f_t); f_t_len2 > f_max * f_max && f_t_len2 > 0.0)
      f_t *= f_max / std::sqrt(f_t_len2);
  }
  const Vec<D> f_td = f_t - f_spring;
  const double spring_energy = 0.5 * s_t * norm2(xi);
  out.damping_work -= 0.5 * dot(h.tangential_damping + f_td, v_t) * dt;
  // Work the spring force takes out of the relative motion, less what the spring stored:
  // in slip this is the slip heat (mu F_n |v_t| dt in steady sliding).
  const double spring_excess =
      -0.5 * dot(spring_force_old + f_spring, v_t) * dt - (spring_energy - spring_energy_old);
  if (sliding)
    out.slip_heat = spring_excess;
  else
    out.stiffness_work = spring_excess;
  // h.xi is the new spring already; with s_t the next step recovers f_spring and the energy
  h.stiffness = s_t;
  h.tangential_damping = f_td;
  h.normal_damping = f_nd;
  out.force = f_t - f_n * n;
  out.elastic_energy = 0.4 * f_elastic * in.delta + spring_energy;

  const auto lever = cross(n, f_t);
  out.torque_i = in.r_i * lever;
  out.torque_j = in.r_j * lever;

  if (opt.rolling_resistance && p.rolling_friction > 0.0) {
    const auto w_rel = in.w_i - in.w_j;
    const double w_len = spin_norm(w_rel);
    if (w_len > 0.0 && dt > 0.0) {
      // constant torque mu_r R* F_n against the relative spin, but never more than stops it
      // within this step (a larger torque would reverse it and chatter, feeding energy in)
      const double torque =
          std::min(p.rolling_friction * in.r_eff * f_n, 0.5 * in.i_eff * w_len / dt);
      const auto tau = (-torque / w_len) * w_rel;
      out.torque_i += tau;
      out.torque_j -= tau;
      out.rolling_work = -spin_dot(tau, w_rel) * dt;
    }
  }

  if (opt.conduction) out.conductance = 2.0 * p.conductivity * a * opt.contact_radius_factor;
  return out;
}

/// As above, deriving the damping constants of the pair on the way.
template <int D>
inline ContactOutput<D> evaluate_contact(const ContactInput<D>& in, const PairParams& p,
                                         const ContactOptions& opt, OracleHistory<D>& h,
                                         double dt) {
  return evaluate_contact(in, p, DampingConstants::of(p), opt, h, dt);
}

}  // namespace tdem

namespace tdem {

/// Books the second half of the last step of a contact that has just opened (its forces
/// of the previous step work over this step's displacement) and clears the history.
/// `in` needs n, v_rel, r_i, r_j, w_i, w_j. Returns the energy removed [J] by the dashpots
/// (damping) and by the spring (stiffness), through the two references.
template <int D>
inline void release_contact(const ContactInput<D>& in, OracleHistory<D>& h, double dt,
                            double& damping_work, double& stiffness_work) {
  const Vec<D> v_t = tangential_velocity(in);
  damping_work =
      0.5 * h.normal_damping * dot(in.v_rel, in.n) * dt - 0.5 * dot(h.tangential_damping, v_t) * dt;
  stiffness_work = -0.5 * dot(h.spring_force(), v_t) * dt + h.spring_energy();
  h = OracleHistory<D>{};
}

}  // namespace tdem
