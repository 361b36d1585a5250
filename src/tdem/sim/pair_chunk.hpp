#pragma once
// The vectorisable middle of the engine's pair kernel, for any contact law
// (src/tdem/contact/contact_law.hpp). One contact is written without a branch in four
// stages: pair_lane_geometry with the law's contact_radius, pair_lane_spring with the law's
// normal, pair_lane_cutback and pair_lane_friction. evaluate_lane is the four in a row for
// one contact (the reference path); the pair kernel's four loops over a chunk of list slots
// (evaluate_slots) run the same stages over several contacts per instruction (2 lanes with
// SSE2, 4 with AVX2, 8 with AVX-512; simulation_pairs.cpp). PairBlock is the buffer those
// loops share and hand to the scatter into the accumulators. The tangential spring with its
// Coulomb limit, the conduction, the heat and the books are common to every law.
//
// The divisions of one contact are merged into one (1/d, R* and m* from one reciprocal), and
// the two Coulomb cut-backs (gross slip, and spring plus dashpot in stick) share one square
// root and one division.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "tdem/contact/contact_history.hpp"
#include "tdem/contact/contact_law.hpp"

namespace tdem {

/// Guards the divisions of lanes whose result is not selected (smallest normal double).
inline constexpr double kTiny = std::numeric_limits<double>::min();

/// List slots per chunk of the pair kernel: its buffer (~70 doubles per slot in 3D) stays in
/// the L1 and L2 caches.
inline constexpr int kPairChunk = 64;

/// What the pair kernel reads of a particle, packed into one record: two cache lines in 3D
/// (96 bytes, 32-byte aligned, so never three), one in 2D (64 bytes, aligned), instead of
/// one line from each of six arrays.
template <int D>
struct alignas(D == 2 ? 64 : 32) PairParticle {
  Vec<D> x;            ///< centre [m]
  double r;            ///< radius [m]
  Vec<D> v;            ///< [m/s]
  double temperature;  ///< [K]
  Spin<D> w;           ///< [rad/s]
  double mass;         ///< [kg]
};

/// The pair kernel's buffer for one chunk of list slots (one per thread): the gather pass
/// writes the inputs, the law's vector loops the results, which the scatter adds to the
/// particles' accumulators. Slots whose pair is apart get zero results, or the heat that
/// releasing the contact books.
template <int D>
struct alignas(64) PairBlock {
  static constexpr int S = kSpinComponents<D>;
  static constexpr int N = kPairChunk;
  // inputs
  alignas(64) double d[D][N];              ///< x_j - x_i [m]
  alignas(64) double v_rel[D][N];          ///< v_i - v_j [m/s]
  alignas(64) double w_lever[S][N];        ///< R_i w_i + R_j w_j [m/s]
  alignas(64) double r_i[N];               ///< [m]
  alignas(64) double r_j[N];               ///< [m]
  alignas(64) double m_num[N];             ///< m* = m_num / m_den [kg^2]
  alignas(64) double m_den[N];             ///< [kg]
  alignas(64) double touching[N];          ///< 1 where the pair touches, else 0 (first loop)
  alignas(64) double temperature_drop[N];  ///< T_i - T_j [K]
  // constants per pair (used when the particles have several materials)
  alignas(64) double law[kLawConstants][N];
  alignas(64) double friction_coefficient[N], conductance_factor[N], heat_share_i[N];
  // the geometry and the law's contact radius, from the first loop to the second
  alignas(64) double n[D][N];   ///< [-]
  alignas(64) double delta[N];  ///< [m]
  alignas(64) double a_c[N];    ///< [m]
  alignas(64) double aux[N];    ///< the law's
  // the law's normal part and the spring's terms, from the second loop to the last
  alignas(64) double v_t[D][N];                      ///< [m/s]
  alignas(64) double f_n[N], f_elastic[N], f_nd[N];  ///< [N]
  alignas(64) double damping_normal[N];              ///< [J]
  alignas(64) double spring_old_v[N];                ///< [W]
  alignas(64) double spring_energy_old[N];           ///< [J]
  alignas(64) double damping_old_v[N];               ///< [W]
  alignas(64) double release_damping[N];             ///< [J]
  alignas(64) double release_stiffness[N];           ///< [J]
  alignas(64) double slide[N], scale[N];             ///< the Coulomb cut-back [-]
  // results
  alignas(64) double force[D][N];     ///< force on i [N] (on j: minus that)
  alignas(64) double torque_i[S][N];  ///< [N m]
  alignas(64) double torque_j[S][N];  ///< [N m]
  alignas(64) double heat_flow[N];    ///< conduction from i to j [W]
  alignas(64) double conductance[N];  ///< H [W/K]
  alignas(64) double heat_i[N];       ///< dissipated heat deposited in i [J]
  alignas(64) double heat_j[N];       ///< dissipated heat deposited in j [J]
  // the thread's sums
  alignas(64) double elastic[N];        ///< stored elastic energy [J]
  alignas(64) double friction[N];       ///< slip heat [J]
  alignas(64) double damping[N];        ///< damping work, of contacts released too [J]
  alignas(64) double stiffness[N];      ///< stiffness-change work [J]
  alignas(64) double plastic[N];        ///< plastic work [J] (written by plastic laws only)
  alignas(64) double overlap_ratio[N];  ///< delta / min(R_i, R_j) [-]

  /// Lane l's constants (the law's first kConstants).
  template <int kConstants>
  void set_params(int l, const PairConstants& q) {
    for (int c = 0; c < kConstants; ++c) law[c][l] = q.law[c];
    friction_coefficient[l] = q.friction;
    conductance_factor[l] = q.conductance_factor;
    heat_share_i[l] = q.heat_share_i;
  }
  template <int kConstants>
  void load_params(int l, PairConstants& q) const {
    for (int c = 0; c < kConstants; ++c) q.law[c] = law[c][l];
    q.friction = friction_coefficient[l];
    q.conductance_factor = conductance_factor[l];
    q.heat_share_i = heat_share_i[l];
  }
};

/// The geometry of one pair: the normal, the overlap, R* and m*, from d, the radii and the
/// masses (the root of the law's chain of square roots and divisions). kWall: j is a wall
/// (r_j = 0, m* = m_num / m_den, R* = R_i).
template <int D, bool kWall = false>
[[gnu::always_inline]] inline void pair_lane_geometry(PairLane<D>& c) {
  double dist2 = 0.0;
  for (int a = 0; a < D; ++a) dist2 += c.d[a] * c.d[a];
  c.dist2 = dist2;
  const double dist = std::sqrt(dist2);
  const double ri = c.r_i, rj = c.r_j, r_sum = ri + rj, m_den = c.m_den;
  // one division for 1/d, R* = R_i R_j / (R_i + R_j) and m* = m_num / m_den
  const double inv = 1.0 / (dist * r_sum * m_den);
  const double inv_dist = r_sum * m_den * inv;
  for (int a = 0; a < D; ++a) c.n[a] = c.d[a] * inv_dist;
  c.delta = r_sum - dist;
  // (a wall: r_j = 0 and R* = R_i)
  c.r_eff = kWall ? ri : ri * rj * (dist * m_den) * inv;
  c.m_eff = c.m_num * (dist * r_sum) * inv;
}

/// The second stage of one contact (the body of the vector loops: no branch, every lane
/// computes the same arithmetic), after the geometry and the law's contact radius: the law's
/// normal force, the tangential velocity, and the spring rotated into the tangent plane and
/// stretched over dt [s] (into c.xi), with the previous step's spring and dashpot terms.
template <class Law, int D>
[[gnu::always_inline]] inline void pair_lane_spring(PairLane<D>& c, const PairConstants& q,
                                                    double dt) {
  double v[D], xi[D], n[D];
  for (int a = 0; a < D; ++a) {
    v[a] = c.v_rel[a];
    xi[a] = c.xi[a];
    n[a] = c.n[a];
  }
  // normal: the law's
  double delta_dot = 0.0;  // > 0 while approaching
  for (int a = 0; a < D; ++a) delta_dot += v[a] * n[a];
  Law::normal(c, q, delta_dot, dt);
  const double nd_old = c.normal_damping;
  c.damping_normal = 0.5 * (nd_old + c.f_nd) * delta_dot * dt;

  // tangential velocity of the contact points: v_rel + w_lever x n, less its normal part
  double v_c[D];
  if constexpr (D == 3) {
    const double w0 = c.w_lever[0], w1 = c.w_lever[1], w2 = c.w_lever[2];
    v_c[0] = v[0] + (w1 * n[2] - w2 * n[1]);
    v_c[1] = v[1] + (w2 * n[0] - w0 * n[2]);
    v_c[2] = v[2] + (w0 * n[1] - w1 * n[0]);
  } else {
    const double w = c.w_lever[0];
    v_c[0] = v[0] + -w * n[1];
    v_c[1] = v[1] + w * n[0];
  }
  double vcn = 0.0;
  for (int a = 0; a < D; ++a) vcn += v_c[a] * n[a];
  double v_t[D];
  for (int a = 0; a < D; ++a) v_t[a] = v_c[a] - vcn * n[a];

  // the spring: previous force and energy, rotation into the tangent plane, stretch
  // (a lane without history has a_old = 0 and xi = 0: no old spring, whatever s_t)
  const double st_old = Law::tangential_stiffness(c.a_old, q);
  double xi_len2_old = 0.0, xin = 0.0, td_old_v = 0.0;
  for (int a = 0; a < D; ++a) {
    xi_len2_old += xi[a] * xi[a];
    xin += xi[a] * n[a];
    td_old_v += c.tangential_damping[a] * v_t[a];
  }
  double spring_old_v = 0.0;  // f_s,old . v_t with f_s,old = -s_t,old xi_old
  for (int a = 0; a < D; ++a) spring_old_v += (-st_old * xi[a]) * v_t[a];
  const double spring_energy_old = 0.5 * st_old * xi_len2_old;
  c.spring_old_v = spring_old_v;
  c.spring_energy_old = spring_energy_old;
  c.damping_old_v = td_old_v;
  // what releasing the contact books, should the pair be apart
  c.release_damping = 0.5 * nd_old * delta_dot * dt - 0.5 * td_old_v * dt;
  c.release_stiffness = -0.5 * spring_old_v * dt + spring_energy_old;
  for (int a = 0; a < D; ++a) xi[a] -= xin * n[a];
  double len2 = 0.0;
  for (int a = 0; a < D; ++a) len2 += xi[a] * xi[a];
  // (len2 = 0: the projected spring is zero and stays zero; no branch in the loop)
  const double rot = std::sqrt(xi_len2_old / std::max(len2, kTiny));
  for (int a = 0; a < D; ++a) {
    c.xi[a] = xi[a] * rot + v_t[a] * dt;
    c.v_t[a] = v_t[a];
  }
}

/// The third stage: the Coulomb cut-back, as the factors pair_lane_friction applies (gross
/// slip cuts the spring back; in stick spring + dashpot is capped). Its own vector loop: the
/// chain of a square root and a division, which the rest of the law then does not wait for.
template <class Law, int D>
[[gnu::always_inline]] inline void pair_lane_cutback(PairLane<D>& c, const PairConstants& q) {
  Law::tangential(c, q);
  const double s_t = c.s_t, gamma_t = c.gamma_t;
  const double f_max = q.friction * c.f_n, f_max2 = f_max * f_max;
  double fs2 = 0.0, ft2 = 0.0;
  for (int a = 0; a < D; ++a) {
    const double fs = -s_t * c.xi[a];
    const double ft = fs - gamma_t * c.v_t[a];
    fs2 += fs * fs;
    ft2 += ft * ft;
  }
  // gross slip as a 0/1 factor: the selections are arithmetic, exact for finite values
  // (1 x + 0 y = x), and the loop has no branch
  const double slide = fs2 > f_max2 ? 1.0 : 0.0, stick = 1.0 - slide;
  const double len2_cut = slide * fs2 + stick * ft2;
  // f_max / |f| < 1 exactly when the force is cut back (no branch in the loop)
  c.slide = slide;
  c.scale = std::min(1.0, f_max / std::sqrt(std::max(len2_cut, kTiny)));
}

/// The last stage: pair_lane_cutback's factors applied, the forces, the new history and the
/// energies of the step [s].
template <class Law, int D>
[[gnu::always_inline]] inline void pair_lane_friction(PairLane<D>& c, const PairConstants& q,
                                                      double dt) {
  Law::tangential(c, q);
  Law::normal_energy(c, q);
  double xi[D], v_t[D], n[D];
  for (int a = 0; a < D; ++a) {
    xi[a] = c.xi[a];
    v_t[a] = c.v_t[a];
    n[a] = c.n[a];
  }
  const double s_t = c.s_t, gamma_t = c.gamma_t;
  const double f_n = c.f_n;
  double fs[D], ft[D];
  for (int a = 0; a < D; ++a) {
    fs[a] = -s_t * xi[a];
    ft[a] = fs[a] - gamma_t * v_t[a];
  }
  const double slide = c.slide, stick = 1.0 - slide, scale = c.scale;
  const double s_xi = slide * scale + stick, s_ft = slide + stick * scale;
  double xi_len2 = 0.0, td_v = 0.0, sp_v = 0.0;
  for (int a = 0; a < D; ++a) {
    xi[a] *= s_xi;
    fs[a] *= s_xi;
    ft[a] = slide * fs[a] + stick * (ft[a] * s_ft);
    xi_len2 += xi[a] * xi[a];
  }
  double f_td[D];
  for (int a = 0; a < D; ++a) {
    f_td[a] = ft[a] - fs[a];
    td_v += f_td[a] * v_t[a];
    sp_v += fs[a] * v_t[a];
  }
  const double spring_energy = 0.5 * s_t * xi_len2;
  const double damping = c.damping_normal - 0.5 * (c.damping_old_v + td_v) * dt;
  const double spring_excess =
      -0.5 * (c.spring_old_v + sp_v) * dt - (spring_energy - c.spring_energy_old);

  // results and the new history
  for (int a = 0; a < D; ++a) {
    c.xi[a] = xi[a];
    c.tangential_damping[a] = f_td[a];
    c.force[a] = ft[a] - f_n * n[a];
  }
  if constexpr (D == 3) {
    c.lever[0] = n[1] * ft[2] - n[2] * ft[1];
    c.lever[1] = n[2] * ft[0] - n[0] * ft[2];
    c.lever[2] = n[0] * ft[1] - n[1] * ft[0];
  } else {
    c.lever[0] = n[0] * ft[1] - n[1] * ft[0];
  }
  c.a_old = c.a_c;  // (the history's contact radius, for the next step's s_t)
  c.normal_damping = c.f_nd;
  c.conductance = q.conductance_factor * c.a_c;
  c.elastic = c.e_normal + spring_energy;
  c.slip_heat = slide * spring_excess;
  c.stiffness_work = stick * spring_excess;
  c.damping_work = damping;
}

/// The contact law of one contact whose geometry (n, delta, R*, m*) is set: the law's
/// contact radius, then the three stages.
template <class Law, int D>
[[gnu::always_inline]] inline void evaluate_lane_geometry_set(PairLane<D>& c,
                                                              const PairConstants& q, double dt) {
  Law::contact_radius(c, q);
  pair_lane_spring<Law, D>(c, q, dt);
  pair_lane_cutback<Law, D>(c, q);
  pair_lane_friction<Law, D>(c, q, dt);
}

/// The contact law of one contact from its inputs and history: every stage in a row. The
/// scalar reference path; the vector loops run the same stages.
template <class Law, int D, bool kWall = false>
[[gnu::always_inline]] inline void evaluate_lane(PairLane<D>& c, const PairConstants& q,
                                                 double dt) {
  pair_lane_geometry<D, kWall>(c);
  evaluate_lane_geometry_set<Law, D>(c, q, dt);
}

/// The list's arrays that the vector loop reads and writes, for one force evaluation.
template <int D>
struct PairSlots {
  const std::uint32_t* offsets;     // CSR row starts of the list
  const std::uint32_t* row;         // particle i of each slot
  const std::uint32_t* partner;     // particle j of each slot
  const PairParticle<D>* particle;  // the packed records
  const std::uint8_t* flags;        // ParticleFlag bits
  const int* material;              // material ids
  const PairConstants* table;       // per material pair (a * n_mat + b)
  int n_mat;
  double* xi[D];  // history columns
  double* td[D];
  double* a;  // contact radius [m]
  double* nd;
  double* law[kLawHistory];

  /// Points the history columns at those of `columns`.
  void use_history(ContactHistoryColumns<D>& columns) {
    for (int a = 0; a < D; ++a) {
      xi[a] = columns.xi(a);
      td[a] = columns.tangential_damping(a);
    }
    a = columns.contact_radius();
    nd = columns.normal_damping();
    for (int c = 0; c < kLawHistory; ++c) law[c] = columns.law(c);
  }
};

/// Law `Law` on every slot [k0, k0 + count) of the slots' history columns, inputs from the
/// block, results into it, in four vector loops (simulation_pairs.cpp; the walls' kernel
/// with kWall: partner j is a wall, R* = R_i, r_j = 0, and it sets the touching flags
/// itself). heat: the routing table (the share of each cause that becomes heat). The arrays
/// are copied into locals first: loads through a shared frame inside the loop would keep GCC
/// from vectorising it. A pair that is apart runs the same arithmetic on finite values (its
/// contact radius is 0), so its results are selected by multiplying with the 0/1 touching
/// flag: written as `touch ? x : 0.0`, GCC 12 stores x under a mask and then reloads and
/// rewrites each column, and the reload waits for the masked store (no store-to-load
/// forwarding): 27 % of the law's time in 3D.
template <class Law, int D, bool kPerPair, bool kWall = false>
void evaluate_slots(const PairSlots<D>& slots, std::uint32_t k0, int count,
                    const PairConstants& uniform, const HeatRouting& heat, double dt,
                    PairBlock<D>& blk) {
  constexpr int S = kSpinComponents<D>;
  constexpr int H = Law::kHistory, C = Law::kConstants;
  double* __restrict h_xi[D];
  double* __restrict h_td[D];
  for (int a = 0; a < D; ++a) {
    h_xi[a] = slots.xi[a] + k0;
    h_td[a] = slots.td[a] + k0;
  }
  double* __restrict h_law[kLawHistory > 0 ? kLawHistory : 1];
  for (int h = 0; h < H; ++h) h_law[h] = slots.law[h] + k0;
  double* __restrict h_a = slots.a + k0;
  double* __restrict h_nd = slots.nd + k0;
  const PairConstants cp = uniform;
  const double fh = heat.slip, dh = heat.damping, ph = heat.plastic;
  // Four loops: the geometry and the law's contact radius (three square roots and a
  // division in one chain), the law's normal force and the spring, the Coulomb cut-back (a
  // square root and a division), the rest. Each loop is short enough for the core to overlap
  // several vectors' latencies.
#pragma omp simd
  for (int l = 0; l < count; ++l) {
    PairLane<D> c;
    for (int a = 0; a < D; ++a) c.d[a] = blk.d[a][l];
    c.r_i = blk.r_i[l];
    c.r_j = blk.r_j[l];
    c.m_num = blk.m_num[l];
    c.m_den = blk.m_den[l];
    for (int h = 0; h < H; ++h) c.law_history[h] = h_law[h][l];
    pair_lane_geometry<D, kWall>(c);
    PairConstants q_lane;  // (a copy of cp per lane would not vectorise: read cp in place)
    if constexpr (kPerPair) blk.template load_params<C>(l, q_lane);
    const PairConstants& q = kPerPair ? q_lane : cp;
    Law::contact_radius(c, q);
    if constexpr (!kWall) {  // (the walls' kernel passes touching candidates only)
      const double r_sum = c.r_i + c.r_j;
      blk.touching[l] = c.dist2 < r_sum * r_sum ? 1.0 : 0.0;
    }
    for (int a = 0; a < D; ++a) blk.n[a][l] = c.n[a];
    blk.delta[l] = c.delta;
    blk.a_c[l] = c.a_c;
    blk.aux[l] = c.aux;
  }
  // (no simd reduction clause: GCC 12 then leaves the loop scalar; the scatter sums)
#pragma omp simd
  for (int l = 0; l < count; ++l) {
    PairLane<D> c;
    for (int a = 0; a < D; ++a) {
      c.n[a] = blk.n[a][l];
      c.v_rel[a] = blk.v_rel[a][l];
      c.xi[a] = h_xi[a][l];
      c.tangential_damping[a] = h_td[a][l];
    }
    for (int s = 0; s < S; ++s) c.w_lever[s] = blk.w_lever[s][l];
    for (int h = 0; h < H; ++h) c.law_history[h] = h_law[h][l];
    c.delta = blk.delta[l];
    c.a_c = blk.a_c[l];
    c.aux = blk.aux[l];
    c.a_old = h_a[l];
    c.normal_damping = h_nd[l];
    PairConstants q_lane;  // (a copy of cp per lane would not vectorise: read cp in place)
    if constexpr (kPerPair) blk.template load_params<C>(l, q_lane);
    const PairConstants& q = kPerPair ? q_lane : cp;
    pair_lane_spring<Law, D>(c, q, dt);
    const double on = blk.touching[l];
    for (int h = 0; h < H; ++h) h_law[h][l] = on * c.law_history[h];  // (apart: none)
    for (int a = 0; a < D; ++a) {
      h_xi[a][l] = c.xi[a];  // stretched; the last loop cuts it back
      blk.v_t[a][l] = c.v_t[a];
    }
    blk.f_n[l] = c.f_n;
    blk.f_elastic[l] = c.f_elastic;
    blk.f_nd[l] = c.f_nd;
    if constexpr (Law::kPlastic) blk.plastic[l] = on * c.plastic;
    blk.damping_normal[l] = c.damping_normal;
    blk.spring_old_v[l] = c.spring_old_v;
    blk.spring_energy_old[l] = c.spring_energy_old;
    blk.damping_old_v[l] = c.damping_old_v;
    blk.release_damping[l] = c.release_damping;
    blk.release_stiffness[l] = c.release_stiffness;
  }
#pragma omp simd
  for (int l = 0; l < count; ++l) {
    PairLane<D> c;
    for (int a = 0; a < D; ++a) {
      c.xi[a] = h_xi[a][l];
      c.v_t[a] = blk.v_t[a][l];
    }
    c.a_c = blk.a_c[l];
    c.aux = blk.aux[l];
    c.f_n = blk.f_n[l];
    PairConstants q_lane;  // (a copy of cp per lane would not vectorise: read cp in place)
    if constexpr (kPerPair) blk.template load_params<C>(l, q_lane);
    const PairConstants& q = kPerPair ? q_lane : cp;
    pair_lane_cutback<Law, D>(c, q);
    blk.slide[l] = c.slide;
    blk.scale[l] = c.scale;
  }
#pragma omp simd
  for (int l = 0; l < count; ++l) {
    PairLane<D> c;
    for (int a = 0; a < D; ++a) {
      c.n[a] = blk.n[a][l];
      c.xi[a] = h_xi[a][l];
      c.v_t[a] = blk.v_t[a][l];
    }
    c.slide = blk.slide[l];
    c.scale = blk.scale[l];
    const double r_i = blk.r_i[l], r_j = blk.r_j[l];
    const double on = blk.touching[l], off = 1.0 - on;  // 1 or 0
    c.delta = blk.delta[l];
    c.a_c = blk.a_c[l];
    c.aux = blk.aux[l];
    for (int h = 0; h < H; ++h) c.law_history[h] = h_law[h][l];
    c.f_n = blk.f_n[l];
    c.f_elastic = blk.f_elastic[l];
    c.f_nd = blk.f_nd[l];
    c.damping_normal = blk.damping_normal[l];
    c.spring_old_v = blk.spring_old_v[l];
    c.spring_energy_old = blk.spring_energy_old[l];
    c.damping_old_v = blk.damping_old_v[l];
    c.release_damping = blk.release_damping[l];
    c.release_stiffness = blk.release_stiffness[l];
    PairConstants q_lane;  // (a copy of cp per lane would not vectorise: read cp in place)
    if constexpr (kPerPair) blk.template load_params<C>(l, q_lane);
    const PairConstants& q = kPerPair ? q_lane : cp;
    pair_lane_friction<Law, D>(c, q, dt);
    const double share_i = q.heat_share_i;
    const double r_min = kWall || r_i < r_j ? r_i : r_j;

    // a pair that is apart: empty history, nothing on the particles but the heat that
    // releasing its contact books (zero when it had no history)
    for (int a = 0; a < D; ++a) {
      h_xi[a][l] = on * c.xi[a];
      h_td[a][l] = on * c.tangential_damping[a];
      blk.force[a][l] = on * c.force[a];
    }
    h_a[l] = on * c.a_old;
    h_nd[l] = on * c.normal_damping;
    for (int s = 0; s < S; ++s) {
      blk.torque_i[s][l] = on * r_i * c.lever[s];
      blk.torque_j[s][l] = on * r_j * c.lever[s];
    }
    const double g = on * c.conductance;
    blk.conductance[l] = g;
    blk.heat_flow[l] = g * blk.temperature_drop[l];
    const double slip = on * c.slip_heat;
    const double damp = on * c.damping_work + off * c.release_damping;
    const double plastic = Law::kPlastic ? blk.plastic[l] : 0.0;  // (elastic laws: none)
    const double heat_made = fh * slip + dh * damp + ph * plastic;
    blk.heat_i[l] = share_i * heat_made;
    blk.heat_j[l] = (1.0 - share_i) * heat_made;
    blk.elastic[l] = on * c.elastic;
    blk.friction[l] = slip;
    blk.damping[l] = damp;
    blk.stiffness[l] = on * c.stiffness_work + off * c.release_stiffness;
    blk.overlap_ratio[l] = on * c.delta / r_min;
  }
}

}  // namespace tdem
