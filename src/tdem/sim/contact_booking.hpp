#pragma once
// What one contact of the reference kernels (the scalar loops over evaluate_lane) gives the
// particles and the books, from its evaluated lane: the same selections and routing as the
// vector loops' last stage (pair_chunk.hpp: evaluate_slots), plus rolling resistance.
#include "tdem/contact/contact_history.hpp"
#include "tdem/contact/contact_law.hpp"
#include "tdem/contact/rolling_resistance.hpp"
#include "tdem/sim/pair_chunk.hpp"

namespace tdem {

/// A contact's history into its lane (the step's entry history), and a lane's new history
/// back (the same fields, the other way).
template <int D>
inline void load_history(const ContactHistory<D>& h, PairLane<D>& c) {
  for (int a = 0; a < D; ++a) {
    c.xi[a] = h.xi[a];
    c.tangential_damping[a] = h.tangential_damping[a];
  }
  c.a_old = h.contact_radius;
  c.normal_damping = h.normal_damping;
  for (int k = 0; k < kLawHistory; ++k) c.law_history[k] = h.law[k];
}
template <int D>
inline void store_history(const PairLane<D>& c, ContactHistory<D>& h) {
  for (int a = 0; a < D; ++a) {
    h.xi[a] = c.xi[a];
    h.tangential_damping[a] = c.tangential_damping[a];
  }
  h.contact_radius = c.a_old;
  h.normal_damping = c.normal_damping;
  for (int k = 0; k < kLawHistory; ++k) h.law[k] = c.law_history[k];
}

/// The lane of pair (i, j) from their records, held_i / held_j: whether they are held (a
/// held particle acts as infinitely heavy, as in the vector kernel's gather), with history h.
template <int D>
inline PairLane<D> pair_lane(const PairParticle<D>& hi, const PairParticle<D>& hj, bool held_i,
                             bool held_j, const ContactHistory<D>& h) {
  PairLane<D> c;
  for (int a = 0; a < D; ++a) {
    c.d[a] = hj.x[a] - hi.x[a];
    c.v_rel[a] = hi.v[a] - hj.v[a];
  }
  const Spin<D> w_lever = hi.r * hi.w + hj.r * hj.w;
  if constexpr (D == 3) {
    for (int s = 0; s < 3; ++s) c.w_lever[s] = w_lever[s];
  } else {
    c.w_lever[0] = w_lever;
  }
  c.r_i = hi.r;
  c.r_j = hj.r;
  // m* = m_i m_j / (m_i + m_j); a held particle acts as infinitely heavy (as gather_slots)
  if (held_i != held_j) {
    c.m_num = held_i ? hj.mass : hi.mass;
    c.m_den = 1.0;
  } else {
    c.m_num = hi.mass * hj.mass;
    c.m_den = hi.mass + hj.mass;
  }
  load_history(h, c);
  return c;
}

/// The lane of a particle against a wall moving at wall_velocity [m/s] (a partner of radius
/// 0), with history h; the caller sets the geometry (n, delta, R*, m*).
template <int D>
inline PairLane<D> wall_lane(const PairParticle<D>& hi, const Vec<D>& wall_velocity,
                             const ContactHistory<D>& h) {
  PairParticle<D> wall{};
  wall.x = hi.x;  // (the caller sets the geometry)
  wall.v = wall_velocity;
  PairLane<D> c = pair_lane(hi, wall, false, false, h);
  c.r_j = 0.0;
  if constexpr (D == 3) {
    for (int s = 0; s < 3; ++s) c.w_lever[s] = hi.r * hi.w[s];
  } else {
    c.w_lever[0] = hi.r * hi.w;
  }
  c.m_num = hi.mass;
  c.m_den = 1.0;
  return c;
}

template <int D>
struct ContactBooking {
  Vec<D> force{};            ///< on i [N]; j receives -force
  Spin<D> torque_i{};        ///< [N m]
  Spin<D> torque_j{};        ///< [N m]
  double conductance = 0.0;  ///< H [W/K]
  double heat_i = 0.0;       ///< dissipated heat deposited in i [J]
  double heat_j = 0.0;       ///< in j (a wall: the wall's share) [J]
  double elastic = 0.0;      ///< stored elastic energy [J]
  double friction = 0.0;     ///< slip and rolling work [J]
  double damping = 0.0;      ///< [J]
  double stiffness = 0.0;    ///< [J]
  double plastic = 0.0;      ///< [J]
};

/// The booking of lane c, evaluated by its law; touching false: the contact has just opened
/// (the release of its history is booked). h receives the contact's new history. rolling:
/// the rolling input, or nullptr without rolling resistance.
template <int D>
inline ContactBooking<D> book_lane(const PairLane<D>& c, bool touching, const PairConstants& q,
                                   const HeatRouting& route, const RollingInput<D>* rolling,
                                   double dt, ContactHistory<D>& h) {
  ContactBooking<D> b;
  double heat = 0.0;
  if (!touching) {
    b.damping = c.release_damping;
    b.stiffness = c.release_stiffness;
    heat = route.damping * b.damping;
    h = ContactHistory<D>{};
  } else {
    for (int a = 0; a < D; ++a) b.force[a] = c.force[a];
    if constexpr (D == 3) {
      for (int a = 0; a < 3; ++a) {
        b.torque_i[a] = c.r_i * c.lever[a];
        b.torque_j[a] = c.r_j * c.lever[a];
      }
    } else {
      b.torque_i = c.r_i * c.lever[0];
      b.torque_j = c.r_j * c.lever[0];
    }
    b.conductance = c.conductance;
    b.elastic = c.elastic;
    b.friction = c.slip_heat;
    b.damping = c.damping_work;
    b.stiffness = c.stiffness_work;
    b.plastic = c.plastic;
    if (rolling) {
      const RollingTorque<D> r = rolling_torque(*rolling, q.rolling_friction, c.r_eff, c.f_n, dt);
      b.torque_i += r.tau;
      b.torque_j -= r.tau;
      b.friction += r.work;
    }
    heat = route.slip * b.friction + route.damping * b.damping + route.plastic * b.plastic;
    store_history(c, h);
  }
  b.heat_i = q.heat_share_i * heat;
  b.heat_j = (1.0 - q.heat_share_i) * heat;
  return b;
}

}  // namespace tdem
