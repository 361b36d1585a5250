#pragma once
// The vectorisable middle of the engine's pair kernel: the Hertz–Mindlin law of
// tdem::evaluate_contact (src/tdem/contact/hertz_mindlin.hpp) without rolling resistance,
// written over a chunk of touching pairs held as structure-of-arrays buffers, branch-free, so
// that the compiler evaluates several contacts per instruction (2 lanes with SSE2, 4 with
// AVX2, 8 with AVX-512). The pair kernel gathers the pairs' inputs and histories into a
// chunk, calls evaluate_pair_chunk, and scatters the results (simulation_pairs.cpp).
//
// Same physics as evaluate_contact to round-off: the divisions of one contact are merged into
// one (1/d, R* and m* from one reciprocal), and the two Coulomb cut-backs (gross slip, and
// spring plus dashpot in stick) share one square root and one division.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "tdem/contact/hertz_mindlin.hpp"

namespace tdem {

/// Pairs per chunk: the buffers (~45 doubles per pair) stay in the L1 cache.
inline constexpr int kPairChunk = 64;

/// Components of a spin: 3 in 3D, 1 (about z) in 2D.
template <int D>
inline constexpr int kSpinComponents = D == 3 ? 3 : 1;

/// Material constants of one material pair, as the chunk kernel uses them.
struct PairChunkParams {
  double e2;                  ///< 2 E* [Pa]
  double g8;                  ///< 8 G* [Pa]
  double c_n, c_t;            ///< DampingConstants
  double friction;            ///< mu [-]
  double conductance_factor;  ///< H = conductance_factor a: 2 k_ij a_real / a [W/(m K)]
  double heat_share_i;        ///< share of the dissipated heat that goes to i [-]
  static PairChunkParams of(const PairParams& p, const ContactOptions& opt) {
    const DampingConstants dc = DampingConstants::of(p);
    return {2.0 * p.e_star, 8.0 * p.g_star,
            dc.c_n,         dc.c_t,
            p.friction,     opt.conduction ? 2.0 * p.conductivity * opt.contact_radius_factor : 0.0,
            p.heat_share_i};
  }
};

/// One chunk of touching pairs, each seen from i towards j.
template <int D>
struct alignas(64) PairChunk {
  static constexpr int S = kSpinComponents<D>;
  static constexpr int N = kPairChunk;
  // inputs
  alignas(64) double d[D][N];        ///< x_j - x_i [m]
  alignas(64) double r_i[N];         ///< radius of i [m]
  alignas(64) double r_j[N];         ///< radius of j [m]
  alignas(64) double m_num[N];       ///< m* = m_num / m_den [kg^2]
  alignas(64) double m_den[N];       ///< [kg]
  alignas(64) double v_rel[D][N];    ///< v_i - v_j [m/s]
  alignas(64) double w_lever[S][N];  ///< R_i w_i + R_j w_j [m/s]
  // history in and out (ContactHistory's fields)
  alignas(64) double xi[D][N];                  ///< tangential spring [m]
  alignas(64) double stiffness[N];              ///< s_t [N/m]
  alignas(64) double tangential_damping[D][N];  ///< [N]
  alignas(64) double normal_damping[N];         ///< [N]
  // material constants per pair (used when the particles have several materials)
  alignas(64) double e2[N];                  ///< 2 E* [Pa]
  alignas(64) double g8[N];                  ///< 8 G* [Pa]
  alignas(64) double c_n[N];                 ///< DampingConstants::c_n
  alignas(64) double c_t[N];                 ///< DampingConstants::c_t
  alignas(64) double friction[N];            ///< mu [-]
  alignas(64) double conductance_factor[N];  ///< H / a [W/(m K)]
  alignas(64) double heat_share_i[N];        ///< share of the dissipated heat of i [-]
  // outputs
  alignas(64) double force[D][N];        ///< force on i [N]
  alignas(64) double lever[S][N];        ///< n x f_t [N]: torque on i is R_i lever, on j R_j lever
  alignas(64) double delta[N];           ///< overlap [m]
  alignas(64) double conductance[N];     ///< H [W/K]
  alignas(64) double elastic[N];         ///< stored elastic energy [J]
  alignas(64) double slip_heat[N];       ///< [J]
  alignas(64) double damping_work[N];    ///< [J]
  alignas(64) double stiffness_work[N];  ///< [J]
  // bookkeeping of the scatter
  std::uint32_t i[N], j[N], k[N];  ///< particles and list slot of each pair

  /// The material constants of pair l (several materials: the kernel's kPerPair).
  void set_params(int l, const PairChunkParams& q) {
    e2[l] = q.e2;
    g8[l] = q.g8;
    c_n[l] = q.c_n;
    c_t[l] = q.c_t;
    friction[l] = q.friction;
    conductance_factor[l] = q.conductance_factor;
    heat_share_i[l] = q.heat_share_i;
  }
};

/// Evaluates pairs [0, count) of the chunk and advances their histories by dt [s]: with
/// kPerPair the material constants of each pair are read from the chunk, else all pairs
/// have those of `pp`.
template <int D, bool kPerPair = false>
inline void evaluate_pair_chunk(PairChunk<D>& c, int count, const PairChunkParams& pp, double dt) {
  // guards the divisions of lanes whose result is not selected (smallest normal double)
  constexpr double kTiny = std::numeric_limits<double>::min();
#pragma omp simd
  for (int l = 0; l < count; ++l) {
    double d[D], v[D], xi[D], n[D];
    for (int a = 0; a < D; ++a) {
      d[a] = c.d[a][l];
      v[a] = c.v_rel[a][l];
      xi[a] = c.xi[a][l];
    }
    double dist2 = 0.0;
    for (int a = 0; a < D; ++a) dist2 += d[a] * d[a];
    const double dist = std::sqrt(dist2);
    const double ri = c.r_i[l], rj = c.r_j[l], r_sum = ri + rj, m_den = c.m_den[l];
    // one division for 1/d, R* = R_i R_j / (R_i + R_j) and m* = m_num / m_den
    const double inv = 1.0 / (dist * r_sum * m_den);
    const double inv_dist = r_sum * m_den * inv;
    for (int a = 0; a < D; ++a) n[a] = d[a] * inv_dist;
    const double delta = r_sum - dist;
    const double r_eff = ri * rj * (dist * m_den) * inv;
    const double m_eff = c.m_num[l] * (dist * r_sum) * inv;

    const double e2 = kPerPair ? c.e2[l] : pp.e2, g8 = kPerPair ? c.g8[l] : pp.g8;
    const double c_n = kPerPair ? c.c_n[l] : pp.c_n, c_t = kPerPair ? c.c_t[l] : pp.c_t;
    const double mu = kPerPair ? c.friction[l] : pp.friction;
    const double h_factor = kPerPair ? c.conductance_factor[l] : pp.conductance_factor;
    const double a_c = std::sqrt(r_eff * delta);  // contact radius [m]
    const double s_n = e2 * a_c, s_t = g8 * a_c;
    const double sqrt_am = std::sqrt(a_c * m_eff);
    const double gamma_n = c_n * sqrt_am, gamma_t = c_t * sqrt_am;

    // normal
    double delta_dot = 0.0;
    for (int a = 0; a < D; ++a) delta_dot += v[a] * n[a];
    const double f_elastic = (2.0 / 3.0) * s_n * delta;
    const double f_n_raw = f_elastic + gamma_n * delta_dot;
    const double f_n = std::max(f_n_raw, 0.0);
    const double f_nd = f_n - f_elastic;
    double damping = 0.5 * (c.normal_damping[l] + f_nd) * delta_dot * dt;

    // tangential velocity of the contact points: v_rel + w_lever x n, less its normal part
    double v_c[D];
    if constexpr (D == 3) {
      const double w0 = c.w_lever[0][l], w1 = c.w_lever[1][l], w2 = c.w_lever[2][l];
      v_c[0] = v[0] + (w1 * n[2] - w2 * n[1]);
      v_c[1] = v[1] + (w2 * n[0] - w0 * n[2]);
      v_c[2] = v[2] + (w0 * n[1] - w1 * n[0]);
    } else {
      const double w = c.w_lever[0][l];
      v_c[0] = v[0] + -w * n[1];
      v_c[1] = v[1] + w * n[0];
    }
    double vcn = 0.0;
    for (int a = 0; a < D; ++a) vcn += v_c[a] * n[a];
    double v_t[D];
    for (int a = 0; a < D; ++a) v_t[a] = v_c[a] - vcn * n[a];

    // the spring: previous force and energy, rotation into the tangent plane, stretch
    const double st_old = c.stiffness[l];
    double xi_len2_old = 0.0, xin = 0.0;
    for (int a = 0; a < D; ++a) {
      xi_len2_old += xi[a] * xi[a];
      xin += xi[a] * n[a];
    }
    double spring_old_v = 0.0;  // f_s,old . v_t with f_s,old = -s_t,old xi_old
    for (int a = 0; a < D; ++a) spring_old_v += (-st_old * xi[a]) * v_t[a];
    const double spring_energy_old = 0.5 * st_old * xi_len2_old;
    for (int a = 0; a < D; ++a) xi[a] -= xin * n[a];
    double len2 = 0.0;
    for (int a = 0; a < D; ++a) len2 += xi[a] * xi[a];
    // (len2 = 0: the projected spring is zero and stays zero; no branch in the loop)
    const double rot = std::sqrt(xi_len2_old / std::max(len2, kTiny));
    for (int a = 0; a < D; ++a) xi[a] = xi[a] * rot + v_t[a] * dt;

    // Coulomb: gross slip cuts the spring back; in stick spring + dashpot is capped
    const double f_max = mu * f_n, f_max2 = f_max * f_max;
    double fs[D], ft[D];
    double fs2 = 0.0, ft2 = 0.0;
    for (int a = 0; a < D; ++a) {
      fs[a] = -s_t * xi[a];
      fs2 += fs[a] * fs[a];
    }
    for (int a = 0; a < D; ++a) {
      ft[a] = fs[a] - gamma_t * v_t[a];
      ft2 += ft[a] * ft[a];
    }
    // gross slip as a 0/1 factor: the selections below are arithmetic, exact for finite
    // values (1 x + 0 y = x), and the loop has no branch
    const double slide = fs2 > f_max2 ? 1.0 : 0.0, stick = 1.0 - slide;
    const double len2_cut = slide * fs2 + stick * ft2;
    // f_max / |f| < 1 exactly when the force is cut back (no branch in the loop)
    const double scale = std::min(1.0, f_max / std::sqrt(std::max(len2_cut, kTiny)));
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
      td_v += (c.tangential_damping[a][l] + f_td[a]) * v_t[a];
      sp_v += fs[a] * v_t[a];
    }
    const double spring_energy = 0.5 * s_t * xi_len2;
    damping -= 0.5 * td_v * dt;
    const double spring_excess =
        -0.5 * (spring_old_v + sp_v) * dt - (spring_energy - spring_energy_old);

    // results and the new history
    for (int a = 0; a < D; ++a) {
      c.xi[a][l] = xi[a];
      c.tangential_damping[a][l] = f_td[a];
      c.force[a][l] = ft[a] - f_n * n[a];
    }
    if constexpr (D == 3) {
      c.lever[0][l] = n[1] * ft[2] - n[2] * ft[1];
      c.lever[1][l] = n[2] * ft[0] - n[0] * ft[2];
      c.lever[2][l] = n[0] * ft[1] - n[1] * ft[0];
    } else {
      c.lever[0][l] = n[0] * ft[1] - n[1] * ft[0];
    }
    c.stiffness[l] = s_t;
    c.normal_damping[l] = f_nd;
    c.delta[l] = delta;
    c.conductance[l] = h_factor * a_c;
    c.elastic[l] = 0.4 * f_elastic * delta + spring_energy;
    c.slip_heat[l] = slide * spring_excess;
    c.stiffness_work[l] = stick * spring_excess;
    c.damping_work[l] = damping;
  }
}

}  // namespace tdem
