// Simulation<D>::pair_kernel: the particle-particle contacts of one force evaluation.
//
// Three short passes per chunk of up to kPairChunk touching pairs, all in the L1 cache:
// gather (walk the CSR half list, test the overlap, copy the pair's inputs and history into
// the chunk's arrays), evaluate (pair_chunk.hpp: the contact law, vectorised over the chunk),
// scatter (forces, torques, heat, conductances into the thread's accumulators, history back
// into the list). Contacts that open are released in the gather pass. Rolling resistance
// takes the fused scalar loop over evaluate_contact (pair_kernel_reference), the reference
// the vectorised path is tested against (tests/unit/test_pair_kernel.cpp).
#include <omp.h>

#include <algorithm>
#include <limits>

#include "tdem/contact/hertz_mindlin.hpp"
#include "tdem/sim/pair_chunk.hpp"
#include "tdem/sim/simulation.hpp"

namespace tdem {

namespace {

template <int D>
inline Spin<D> spin_of(const double (&s)[kSpinComponents<D>][kPairChunk], int l) {
  if constexpr (D == 3)
    return Vec3{{s[0][l], s[1][l], s[2][l]}};
  else
    return s[0][l];
}
}  // namespace

template <int D>
void Simulation<D>::pair_kernel(double dt) {
  auto& p = particles;
  const long n = static_cast<long>(p.size());
  const std::uint8_t* flags = p.flags.data();
  const int* material = p.material.data();
  Hot* hot = m_hot.data();
  bool any_fixed = false;
  int mat_lo = std::numeric_limits<int>::max(), mat_hi = std::numeric_limits<int>::lowest();
  // gather what the kernel reads into the packed records
  const int nt = static_cast<int>(m_acc.size());
#pragma omp parallel for num_threads(nt) if (nt > 1) schedule(static) reduction(||           \
                                                                                : any_fixed) \
    reduction(min                                                                            \
              : mat_lo) reduction(max                                                        \
                                  : mat_hi)
  for (long i = 0; i < n; ++i) {
    Hot& h = hot[i];
    h.x = p.x[i];
    h.r = p.radius[i];
    h.v = p.v[i];
    h.temperature = p.temperature[i];
    h.w = p.w[i];
    h.mass = p.mass[i];
    any_fixed = any_fixed || (flags[i] & kFixedMotion);
    mat_lo = std::min(mat_lo, material[i]);
    mat_hi = std::max(mat_hi, material[i]);
  }
  const bool single = n > 0 && mat_lo == mat_hi;
  if (params.contact.rolling_resistance)
    pair_kernel_reference(dt, any_fixed, single ? mat_lo : -1);
  else
    pair_kernel_chunked(dt, any_fixed, single ? mat_lo : -1);
  for (const Tally& tl : m_tally) {
    m_stats.particle_contacts += tl.contacts;
    m_stats.max_overlap_ratio = std::max(m_stats.max_overlap_ratio, tl.max_overlap_ratio);
  }
}

template <int D>
void Simulation<D>::pair_kernel_chunked(double dt, bool any_fixed, int single_material) {
  auto& p = particles;
  const long n = static_cast<long>(p.size());
  const int nt = static_cast<int>(m_acc.size());
  const std::uint32_t* offsets = m_list.offsets().data();
  const std::uint32_t* partners = m_list.partners().data();
  ContactHistory<D>* history = m_list.history().data();
  double* conductance = m_list.conductance().data();
  const bool frictional_heat = params.frictional_heat, damping_heat = params.damping_heat;
  const std::uint8_t* flags = p.flags.data();
  const Hot* hot = m_hot.data();
  const int* material = p.material.data();
  const bool uniform = single_material >= 0;
  const int n_mat = materials.size();
  m_pair_table.resize(static_cast<std::size_t>(n_mat) * n_mat);
  for (int a = 0; a < n_mat; ++a)
    for (int b = 0; b < n_mat; ++b)
      m_pair_table[a * n_mat + b] = PairChunkParams::of(materials.pair(a, b), params.contact);
  const PairChunkParams* table = m_pair_table.data();
  const PairChunkParams cp = uniform ? table[single_material * (n_mat + 1)] : PairChunkParams{};
  if (m_chunks.size() < static_cast<std::size_t>(nt)) m_chunks.resize(nt);

#pragma omp parallel num_threads(nt) if (nt > 1)
  {
    const int team = omp_get_num_threads();
    for (int part = omp_get_thread_num(); part < nt; part += team) {
      auto& acc_vec = m_acc[part];
      acc_vec.assign(static_cast<std::size_t>(n), Acc{});
      Acc* acc = acc_vec.data();
      PairChunk<D>& c = m_chunks[part];
      Tally tl{};
      int count = 0;

      // evaluate the gathered pairs, then add their results to the particles
      auto flush = [&] {
        if (uniform)
          evaluate_pair_chunk<D, false>(c, count, cp, dt);
        else
          evaluate_pair_chunk<D, true>(c, count, cp, dt);
        for (int l = 0; l < count; ++l) {
          const double share_i = uniform ? cp.heat_share_i : c.heat_share_i[l];
          const double share_j = 1.0 - share_i;
          const std::uint32_t i = c.i[l], j = c.j[l], k = c.k[l];
          ContactHistory<D>& h = history[k];
          Vec<D> f;
          for (int a = 0; a < D; ++a) {
            h.xi[a] = c.xi[a][l];
            h.tangential_damping[a] = c.tangential_damping[a][l];
            f[a] = c.force[a][l];
          }
          h.stiffness = c.stiffness[l];
          h.normal_damping = c.normal_damping[l];
          const Spin<D> lever = spin_of<D>(c.lever, l);
          const double g = c.conductance[l];
          conductance[k] = g;
          const double q = g * (hot[i].temperature - hot[j].temperature);  // i -> j [W]
          const double friction = c.slip_heat[l], damping = c.damping_work[l];
          const double heat = (frictional_heat ? friction : 0.0) + (damping_heat ? damping : 0.0);
          Acc& ai = acc[i];
          Acc& aj = acc[j];
          ai.f += f;
          aj.f -= f;
          ai.torque += c.r_i[l] * lever;
          aj.torque += c.r_j[l] * lever;
          ai.heat_rate -= q;
          aj.heat_rate += q;
          ai.conductance_sum += g;
          aj.conductance_sum += g;
          ai.heat_pending += share_i * heat;
          aj.heat_pending += share_j * heat;
          tl.elastic += c.elastic[l];
          tl.friction += friction;
          tl.damping += damping;
          tl.stiffness += c.stiffness_work[l];
          // max of delta / R_min without a division per contact
          const double delta = c.delta[l], r_min = std::min(c.r_i[l], c.r_j[l]);
          if (delta > tl.max_overlap_ratio * r_min)
            tl.max_overlap_ratio = std::max(tl.max_overlap_ratio, delta / r_min);
        }
        tl.contacts += count;
        count = 0;
      };

      for (std::uint32_t i = m_row_split[part]; i < m_row_split[part + 1]; ++i) {
        const Hot& hi = hot[i];
        const bool fixed_i = any_fixed && (flags[i] & kFixedMotion);
        const PairChunkParams* row_table = table + (uniform ? 0 : material[i] * n_mat);
        for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
          const std::uint32_t j = partners[k];
          const Hot& hj = hot[j];
          const Vec<D> d = hj.x - hi.x;
          const double dist2 = norm2(d);
          const double r_sum = hi.r + hj.r;
          if (dist2 >= r_sum * r_sum) {
            if (history[k].active()) {
              const ContactInput<D> in = pair_kinematics(hi, hj, d / std::sqrt(dist2));
              double damping = 0.0, stiffness = 0.0;
              release_contact(in, history[k], dt, damping, stiffness);
              const double share_i =
                  uniform ? cp.heat_share_i : row_table[material[j]].heat_share_i;
              const double share_j = 1.0 - share_i;
              const double heat = damping_heat ? damping : 0.0;
              acc[i].heat_pending += share_i * heat;
              acc[j].heat_pending += share_j * heat;
              tl.damping += damping;
              tl.stiffness += stiffness;
            }
            conductance[k] = 0.0;
            continue;
          }
          const int l = count;
          for (int a = 0; a < D; ++a) {
            c.d[a][l] = d[a];
            c.v_rel[a][l] = hi.v[a] - hj.v[a];
          }
          c.r_i[l] = hi.r;
          c.r_j[l] = hj.r;
          const Spin<D> w_lever = hi.r * hi.w + hj.r * hj.w;
          if constexpr (D == 3) {
            for (int a = 0; a < 3; ++a) c.w_lever[a][l] = w_lever[a];
          } else {
            c.w_lever[0][l] = w_lever;
          }
          // m* = m_i m_j / (m_i + m_j); a held particle acts as infinitely heavy
          const bool fixed_j = any_fixed && (flags[j] & kFixedMotion);
          if (fixed_i == fixed_j) {
            c.m_num[l] = hi.mass * hj.mass;
            c.m_den[l] = hi.mass + hj.mass;
          } else {
            c.m_num[l] = fixed_i ? hj.mass : hi.mass;
            c.m_den[l] = 1.0;
          }
          const ContactHistory<D>& h = history[k];
          for (int a = 0; a < D; ++a) {
            c.xi[a][l] = h.xi[a];
            c.tangential_damping[a][l] = h.tangential_damping[a];
          }
          c.stiffness[l] = h.stiffness;
          c.normal_damping[l] = h.normal_damping;
          if (!uniform) c.set_params(l, row_table[material[j]]);
          c.i[l] = i;
          c.j[l] = j;
          c.k[l] = k;
          if (++count == kPairChunk) flush();
        }
      }
      if (count > 0) flush();
      m_tally[part] = tl;
    }
  }
}

template <int D>
void Simulation<D>::pair_kernel_reference(double dt, bool any_fixed, int single_material) {
  auto& p = particles;
  const long n = static_cast<long>(p.size());
  const int nt = static_cast<int>(m_acc.size());
  const std::uint32_t* offsets = m_list.offsets().data();
  const std::uint32_t* partners = m_list.partners().data();
  ContactHistory<D>* history = m_list.history().data();
  double* conductance = m_list.conductance().data();
  const bool rolling = params.contact.rolling_resistance;
  const bool frictional_heat = params.frictional_heat, damping_heat = params.damping_heat;
  const ContactOptions opt = params.contact;
  const int* material = p.material.data();
  const Hot* hot = m_hot.data();
  const bool single = single_material >= 0;
  const PairParams pp0 = single ? materials.pair(single_material, single_material) : PairParams{};
  const DampingConstants dc0 = DampingConstants::of(pp0);

#pragma omp parallel num_threads(nt) if (nt > 1)
  {
    const int team = omp_get_num_threads();
    for (int part = omp_get_thread_num(); part < nt; part += team) {
      auto& acc_vec = m_acc[part];
      acc_vec.assign(static_cast<std::size_t>(n), Acc{});
      Acc* acc = acc_vec.data();
      Tally tl{};
      // shares the heat of one contact between i (a) and j (b); sums the causes
      auto book = [&](Acc& a, Acc& b, double share, double friction, double damping,
                      double stiffness) {
        const double heat = (frictional_heat ? friction : 0.0) + (damping_heat ? damping : 0.0);
        a.heat_pending += share * heat;
        b.heat_pending += (1.0 - share) * heat;
        tl.friction += friction;
        tl.damping += damping;
        tl.stiffness += stiffness;
      };
      for (std::uint32_t i = m_row_split[part]; i < m_row_split[part + 1]; ++i) {
        const Hot hi = hot[i];
        Acc ai{};
        for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
          const std::uint32_t j = partners[k];
          const Hot& hj = hot[j];
          const Vec<D> d = hj.x - hi.x;
          const double dist2 = norm2(d);
          const double r_sum = hi.r + hj.r;
          if (dist2 >= r_sum * r_sum) {
            if (history[k].active()) {
              const ContactInput<D> in = pair_kinematics(hi, hj, d / std::sqrt(dist2));
              const PairParams& pp = single ? pp0 : materials.pair(material[i], material[j]);
              double damping = 0.0, stiffness = 0.0;
              release_contact(in, history[k], dt, damping, stiffness);
              book(ai, acc[j], pp.heat_share_i, 0.0, damping, stiffness);
            }
            conductance[k] = 0.0;
            continue;
          }
          const double dist = std::sqrt(dist2);
          ContactInput<D> in;
          in.n = d / dist;
          in.delta = r_sum - dist;
          in.r_i = hi.r;
          in.r_j = hj.r;
          in.r_eff = in.r_i * in.r_j / r_sum;
          in.v_rel = hi.v - hj.v;
          in.w_i = hi.w;
          in.w_j = hj.w;
          if (!any_fixed) {
            in.m_eff = hi.mass * hj.mass / (hi.mass + hj.mass);
            in.i_eff = rolling ? p.inertia[i] * p.inertia[j] / (p.inertia[i] + p.inertia[j]) : 0.0;
          } else {
            // a held particle acts as infinitely heavy for the damping
            const bool fi = p.fixed_motion(i), fj = p.fixed_motion(j);
            in.m_eff = fi && fj ? hi.mass * hj.mass / (hi.mass + hj.mass)
                       : fi     ? hj.mass
                       : fj     ? hi.mass
                                : hi.mass * hj.mass / (hi.mass + hj.mass);
            in.i_eff = fi && fj ? 0.0
                       : fi     ? p.inertia[j]
                       : fj     ? p.inertia[i]
                                : p.inertia[i] * p.inertia[j] / (p.inertia[i] + p.inertia[j]);
          }
          const PairParams& pp = single ? pp0 : materials.pair(material[i], material[j]);
          const ContactOutput<D> out = evaluate_contact(
              in, pp, single ? dc0 : DampingConstants::of(pp), opt, history[k], dt);

          Acc& aj = acc[j];
          ai.f += out.force;
          aj.f -= out.force;
          ai.torque += out.torque_i;
          aj.torque += out.torque_j;
          const double q = out.conductance * (hi.temperature - hj.temperature);  // i -> j [W]
          ai.heat_rate -= q;
          aj.heat_rate += q;
          conductance[k] = out.conductance;
          ai.conductance_sum += out.conductance;
          aj.conductance_sum += out.conductance;
          tl.elastic += out.elastic_energy;
          book(ai, aj, pp.heat_share_i, out.slip_heat + out.rolling_work, out.damping_work,
               out.stiffness_work);
          ++tl.contacts;
          // max of delta / R_min without a division per contact
          if (const double r_min = std::min(in.r_i, in.r_j);
              in.delta > tl.max_overlap_ratio * r_min)
            tl.max_overlap_ratio = std::max(tl.max_overlap_ratio, in.delta / r_min);
        }
        acc[i].add(ai);
      }
      m_tally[part] = tl;
    }
  }
}

template void Simulation<2>::pair_kernel(double);
template void Simulation<3>::pair_kernel(double);

}  // namespace tdem
