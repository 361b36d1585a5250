#pragma once
// The Hertz–Mindlin contact law with viscous damping, rolling resistance, conduction and
// frictional heat (MODEL.md §3–4), evaluated once per contact for forces and heat alike.
// Particle–particle and particle–wall contacts share it (a wall has R = m = infinity).
#include <cmath>

#include "tdem/core/vec.hpp"
#include "tdem/state/material.hpp"

namespace tdem {

/// Switches of the contact law, fixed for a run.
struct ContactOptions {
  bool rolling_resistance = false;  ///< constant-torque rolling friction
  bool conduction = true;           ///< contact conduction H = 2 k a
  /// a_real / a_sim = (E_sim / E_real)^(1/3) when a softened E is used (1 = off)
  double contact_radius_factor = 1.0;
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
};

/// What one evaluation produces.
template <int D>
struct ContactOutput {
  Vec<D> force;          ///< force on i [N]; j receives -force
  Spin<D> torque_i;      ///< torque on i [N m]
  Spin<D> torque_j;      ///< torque on j [N m]
  double conductance;    ///< H = 2 k_ij a [W/K]
  double slip_heat;      ///< energy removed by Coulomb slip in this step [J]
  double damping_work;   ///< energy removed by viscous damping in this step [J]
  double rolling_work;   ///< energy removed by rolling resistance in this step [J]
  double elastic_energy; ///< stored normal + tangential elastic energy after the step [J]
  double normal_force;   ///< F_n >= 0 [N]
};

/// Evaluates the contact and advances its tangential spring `xi` [m] by one step dt [s].
template <int D>
inline ContactOutput<D> evaluate_contact(const ContactInput<D>& in, const PairParams& p,
                                         const ContactOptions& opt, Vec<D>& xi, double dt) {
  ContactOutput<D> out{};
  const Vec<D>& n = in.n;
  const double a = std::sqrt(in.r_eff * in.delta);  // contact radius [m]
  const double s_n = 2.0 * p.e_star * a;             // normal stiffness [N/m]
  const double s_t = 8.0 * p.g_star * a;             // tangential stiffness [N/m]
  constexpr double kDampFactor = -1.8257418583505538;  // -2 sqrt(5/6)
  const double gamma_n = kDampFactor * p.beta * std::sqrt(s_n * in.m_eff);
  const double gamma_t = kDampFactor * p.beta * std::sqrt(s_t * in.m_eff);

  // Normal: Hertz spring plus dashpot, no attraction.
  const double delta_dot = dot(in.v_rel, n);  // > 0 while approaching
  const double f_elastic = (2.0 / 3.0) * s_n * in.delta;  // = 4/3 E* sqrt(R*) delta^1.5
  double f_n = f_elastic + gamma_n * delta_dot;
  if (f_n < 0.0) f_n = 0.0;
  out.normal_force = f_n;
  out.damping_work = (f_n - f_elastic) * delta_dot * dt;

  // Tangential: relative velocity of the contact points, spring kept in the tangent plane.
  const Vec<D> v_c = in.v_rel + cross(in.r_i * in.w_i + in.r_j * in.w_j, n);
  const Vec<D> v_t = v_c - dot(v_c, n) * n;
  const double xi_len_old = norm(xi);
  xi -= dot(xi, n) * n;
  if (const double len = norm(xi); len > 0.0) xi *= xi_len_old / len;
  xi += v_t * dt;

  const double f_max = p.friction * f_n;
  const Vec<D> f_spring = -s_t * xi;
  const double f_spring_len = norm(f_spring);
  Vec<D> f_t;
  if (f_spring_len > f_max) {
    // Gross slip: the spring is cut back to the Coulomb limit; what it loses is slip heat.
    const double scale = f_spring_len > 0.0 ? f_max / f_spring_len : 0.0;
    const Vec<D> xi_new = xi * scale;
    out.slip_heat = 0.5 * s_t * (norm2(xi) - norm2(xi_new));
    xi = xi_new;
    f_t = f_spring * scale;
  } else {
    // Stick: spring plus dashpot, the total still bounded by Coulomb.
    f_t = f_spring - gamma_t * v_t;
    const double f_t_len = norm(f_t);
    if (f_t_len > f_max && f_t_len > 0.0) f_t *= f_max / f_t_len;
    out.damping_work -= dot(f_t - f_spring, v_t) * dt;
  }
  out.force = f_t - f_n * n;
  out.elastic_energy = 0.4 * f_elastic * in.delta + 0.5 * s_t * norm2(xi);

  const auto lever = cross(n, f_t);
  out.torque_i = in.r_i * lever;
  out.torque_j = in.r_j * lever;

  if (opt.rolling_resistance && p.rolling_friction > 0.0) {
    const auto w_rel = in.w_i - in.w_j;
    const double w_len = spin_norm(w_rel);
    if (w_len > 0.0) {
      const auto tau = (-p.rolling_friction * in.r_eff * f_n / w_len) * w_rel;
      out.torque_i += tau;
      out.torque_j -= tau;
      out.rolling_work = -spin_dot(tau, w_rel) * dt;
    }
  }

  if (opt.conduction) out.conductance = 2.0 * p.conductivity * a * opt.contact_radius_factor;
  return out;
}

}  // namespace tdem
