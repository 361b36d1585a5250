// Simulation<D>::pair_kernel: the particle-particle contacts of one force evaluation.
//
// The half list is walked in chunks of kPairChunk consecutive slots, three passes per chunk,
// all in the L1 cache. The gather copies what the law needs of the two particles of each
// slot from their packed records into the chunk's PairBlock: with AVX-512 and no held
// particle 8 slots at a time, the records loaded whole and transposed in registers
// (gather_slots_vector), otherwise scalar, row by row (gather_slots). evaluate_slots
// (pair_chunk.hpp: four vector loops) evaluates the law for every slot, touching or not,
// reading and writing the slot's history columns in place and keeping the results of the
// touching ones (a pair that is apart gets empty history and books what releasing its
// contact costs). scatter_slots adds the block to the part's accumulators: row i's sums stay
// in registers while the row lasts, partner j's are added slot by slot (with AVX-512 as
// whole accumulator rows transposed out of the block's columns). With several threads each
// thread's particles (thread_split) are split into Simulation::kPartsPerThread parts; in the
// one parallel region each thread first runs its own wall slots (walls_of_thread), then its
// own parts, then takes the last ones left of another's (PartQueues); the records pass and
// the reduction follow who ran which part (next_thread_rows). The kernel is compiled for
// every registered contact law (src/tdem/contact/contact_laws.hpp) and takes the law of the
// run's pairs. Rolling resistance, pairs of several laws (or
// SimParams::reference_pair_kernel) take the fused scalar loop over evaluate_lane
// (pair_kernel_reference: the same law stages, one contact at a time), the reference the
// vectorised paths are tested against (tests/unit/test_pair_kernel.cpp,
// tests/unit/test_threading.cpp, tests/unit/test_pair_kernel_2d.cpp).
#include <omp.h>
#if defined(__AVX512F__)
#include <immintrin.h>
// GCC 12's AVX-512 shuffle intrinsics pass an undefined merge operand, which
// -Wmaybe-uninitialized reports once they are inlined (a false positive)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <algorithm>
#include <limits>

#include "tdem/contact/contact_laws.hpp"
#include "tdem/sim/contact_booking.hpp"
#include "tdem/sim/pair_chunk.hpp"
#include "tdem/sim/simulation.hpp"

namespace tdem {

namespace {

#if defined(__AVX512F__)
/// Transposes 8 x 8 doubles in registers: on return r[m][f] is what on entry was r[f][m].
[[gnu::always_inline]] inline void transpose8(__m512d (&r)[8]) {
  __m512d t[8], u[8];
  for (int p = 0; p < 4; ++p) {  // pairs of fields, slot by slot: (r0[0] r1[0]) (r0[2] r1[2])..
    t[2 * p] = _mm512_unpacklo_pd(r[2 * p], r[2 * p + 1]);
    t[2 * p + 1] = _mm512_unpackhi_pd(r[2 * p], r[2 * p + 1]);
  }
  for (int h = 0; h < 2; ++h) {  // 128-bit lanes 0 and 2 (slots 0, 4 ...), 1 and 3
    for (int o = 0; o < 2; ++o) {
      u[4 * h + o] = _mm512_shuffle_f64x2(t[4 * h + o], t[4 * h + 2 + o], 0x88);
      u[4 * h + 2 + o] = _mm512_shuffle_f64x2(t[4 * h + o], t[4 * h + 2 + o], 0xdd);
    }
  }
  for (int m = 0; m < 4; ++m) {
    r[m] = _mm512_shuffle_f64x2(u[m], u[4 + m], 0x88);
    r[m + 4] = _mm512_shuffle_f64x2(u[m], u[4 + m], 0xdd);
  }
}
#endif

/// Systems of this many particles or more ask for the partners' records and accumulators
/// one chunk ahead. Their ~160 bytes per particle then exceed the caches (8 MB at 50,000),
/// and the partners' addresses are too irregular for the hardware prefetchers: at 1e6
/// spheres in the order scenario runs use, 100.2 -> 96.4 ns per particle-step (140 -> 115
/// with the coarser sort before 2026-12-16 afternoon); lattice order 103 -> 100. Below, the
/// lines are in cache already and the prefetches only take load slots (+5 % at 1e4).
/// docs/BENCHMARKS.md, "Scaling in N".
constexpr std::size_t kPrefetchParticles = 50000;

/// Prefetches the records and accumulators (acc[j - lo]) of the partners of slots
/// [k, k_end).
template <int D, class Acc>
inline void prefetch_partners(const std::uint32_t* partner, const PairParticle<D>* hot, Acc* acc,
                              std::uint32_t lo, std::uint32_t k, std::uint32_t k_end) {
  for (; k < k_end; ++k) {
    const std::uint32_t j = partner[k];
    const char* record = reinterpret_cast<const char*>(hot + j);
    __builtin_prefetch(record);
    if constexpr (sizeof(PairParticle<D>) > 64)  // 3D: two lines (32-byte aligned)
      __builtin_prefetch(record + sizeof(PairParticle<D>) - 1);
    __builtin_prefetch(acc + (j - lo), 1);
  }
}

/// The first pass over slots [k0, k0 + count): what the law needs of the two particles of
/// each slot, from their records into the block's input columns, scalar (with held
/// particles, or without AVX-512; gather_slots_vector otherwise). Walks the rows the slots
/// belong to, so that particle i is read once per row.
template <int D, int C, bool kPerPair, bool kAnyFixed>
void gather_slots(const PairSlots<D>& slots, std::uint32_t k0, int count, PairBlock<D>& block) {
  constexpr int S = kSpinComponents<D>;
  // restrict: the block's stores do not alias the records, so loads need not wait for them
  PairBlock<D>* __restrict blk = &block;
  const std::uint32_t* __restrict offsets = slots.offsets;
  const std::uint32_t* __restrict partners = slots.partner;
  const PairParticle<D>* __restrict hot = slots.particle;
  const std::uint8_t* __restrict flags = slots.flags;
  const int* __restrict material = slots.material;
  const PairConstants* __restrict table = slots.table;
  const int n_mat = slots.n_mat;
  const std::uint32_t k_end = k0 + count;
  for (std::uint32_t i = slots.row[k0], k = k0; k < k_end; ++i) {
    const std::uint32_t row_end = std::min(offsets[i + 1], k_end);
    const PairParticle<D> hi = hot[i];
    const bool held_i = kAnyFixed && (flags[i] & kFixedMotion);
    const PairConstants* row_table = table + (kPerPair ? material[i] * n_mat : 0);
    for (; k < row_end; ++k) {
      const int l = static_cast<int>(k - k0);
      const std::uint32_t j = partners[k];
      const PairParticle<D>& hj = hot[j];
      for (int a = 0; a < D; ++a) {
        blk->d[a][l] = hj.x[a] - hi.x[a];
        blk->v_rel[a][l] = hi.v[a] - hj.v[a];
      }
      blk->r_i[l] = hi.r;
      blk->r_j[l] = hj.r;
      const Spin<D> w_lever = hi.r * hi.w + hj.r * hj.w;
      if constexpr (D == 3) {
        for (int s = 0; s < S; ++s) blk->w_lever[s][l] = w_lever[s];
      } else {
        blk->w_lever[0][l] = w_lever;
      }
      // m* = m_i m_j / (m_i + m_j); a held particle acts as infinitely heavy
      const bool held_j = kAnyFixed && (flags[j] & kFixedMotion);
      if (held_i != held_j) {
        blk->m_num[l] = held_i ? hj.mass : hi.mass;
        blk->m_den[l] = 1.0;
      } else {
        blk->m_num[l] = hi.mass * hj.mass;
        blk->m_den[l] = hi.mass + hj.mass;
      }
      blk->temperature_drop[l] = hi.temperature - hj.temperature;
      if constexpr (kPerPair) blk->template set_params<C>(l, row_table[material[j]]);
    }
  }
}

#if defined(__AVX512F__)
/// gather_slots without held particles, 8 slots at a time: the records of the 8 slots'
/// particles i and j are loaded whole (2D: one vector, x R v T w m; 3D: x R v T as one
/// vector, spin and mass as half of one), transposed into fields over the slots, and
/// combined with vector arithmetic; the block's input columns are written 8 slots per store.
template <int D, int C, bool kPerPair>
void gather_slots_vector(const PairSlots<D>& slots, std::uint32_t k0, int count,
                         PairBlock<D>& block) {
  constexpr int kFields = D == 3 ? 12 : 8;  // doubles per record
  static_assert(sizeof(PairParticle<D>) == kFields * sizeof(double), "x R v T w m, packed");
  constexpr int kR = D, kV = D + 1, kT = 2 * D + 1;  // field offsets of R, v, T
  PairBlock<D>* __restrict blk = &block;
  const std::uint32_t* __restrict pair_row = slots.row;
  const std::uint32_t* __restrict partners = slots.partner;
  const double* __restrict hot = reinterpret_cast<const double*>(slots.particle);
  // 3D: fields 8..11 (spin, mass) of the records of slots m and m + 4 as one vector, then
  // gathered into columns from lanes (w0 w0 w2 w2 | w0 w0 w2 w2) of pairs of slots
  const __m512i pick_even = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
  const __m512i pick_odd = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  auto spin_and_mass = [&](const std::uint32_t(&p)[8], __m512d(&col)[4]) {
    __m512d z[4];
    for (int m = 0; m < 4; ++m)
      z[m] = _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(hot + 12 * p[m] + 8)),
                                _mm256_loadu_pd(hot + 12 * p[m + 4] + 8), 1);
    const __m512d lo01 = _mm512_unpacklo_pd(z[0], z[1]), hi01 = _mm512_unpackhi_pd(z[0], z[1]);
    const __m512d lo23 = _mm512_unpacklo_pd(z[2], z[3]), hi23 = _mm512_unpackhi_pd(z[2], z[3]);
    col[0] = _mm512_permutex2var_pd(lo01, pick_even, lo23);  // w0
    col[1] = _mm512_permutex2var_pd(hi01, pick_even, hi23);  // w1
    col[2] = _mm512_permutex2var_pd(lo01, pick_odd, lo23);   // w2
    col[3] = _mm512_permutex2var_pd(hi01, pick_odd, hi23);   // mass
  };
  for (int l0 = 0; l0 < count; l0 += 8) {  // (columns hold 64 slots: l0 + 8 <= 64)
    std::uint32_t pi[8], pj[8];
    for (int m = 0; m < 8; ++m) {
      // slots past the chunk repeat its last one (their columns are not read)
      const std::uint32_t k = k0 + static_cast<std::uint32_t>(std::min(l0 + m, count - 1));
      pi[m] = pair_row[k];
      pj[m] = partners[k];
    }
    __m512d a[8], b[8];  // the first 8 fields of i's and of j's records
    __m512d wa[kSpinComponents<D> + 1], wb[kSpinComponents<D> + 1];  // spin, mass
    for (int m = 0; m < 8; ++m) {
      a[m] = _mm512_loadu_pd(hot + kFields * pi[m]);
      b[m] = _mm512_loadu_pd(hot + kFields * pj[m]);
    }
    transpose8(a);
    transpose8(b);
    if constexpr (D == 3) {
      spin_and_mass(pi, wa);
      spin_and_mass(pj, wb);
    } else {
      wa[0] = a[6];
      wa[1] = a[7];
      wb[0] = b[6];
      wb[1] = b[7];
    }
    for (int c = 0; c < D; ++c) {
      _mm512_store_pd(blk->d[c] + l0, _mm512_sub_pd(b[c], a[c]));
      _mm512_store_pd(blk->v_rel[c] + l0, _mm512_sub_pd(a[kV + c], b[kV + c]));
    }
    for (int c = 0; c < kSpinComponents<D>; ++c)
      _mm512_store_pd(blk->w_lever[c] + l0,
                      _mm512_fmadd_pd(a[kR], wa[c], _mm512_mul_pd(b[kR], wb[c])));
    constexpr int kM = kSpinComponents<D>;
    _mm512_store_pd(blk->r_i + l0, a[kR]);
    _mm512_store_pd(blk->r_j + l0, b[kR]);
    _mm512_store_pd(blk->m_num + l0, _mm512_mul_pd(wa[kM], wb[kM]));
    _mm512_store_pd(blk->m_den + l0, _mm512_add_pd(wa[kM], wb[kM]));
    _mm512_store_pd(blk->temperature_drop + l0, _mm512_sub_pd(a[kT], b[kT]));
  }
  if constexpr (kPerPair) {
    const int* __restrict material = slots.material;
    const int n_mat = slots.n_mat;
    for (int l = 0; l < count; ++l) {
      const std::uint32_t k = k0 + static_cast<std::uint32_t>(l);
      blk->template set_params<C>(
          l, slots.table[material[pair_row[k]] * n_mat + material[partners[k]]]);
    }
  }
}
#endif

/// A thread's sums over the blocks it has scattered.
struct BlockSums {
  double elastic = 0.0, friction = 0.0, damping = 0.0, stiffness = 0.0, plastic = 0.0;  // [J]
  double touching = 0.0;       // touching pairs
  double overlap_ratio = 0.0;  // the largest delta / min(R_i, R_j)
  double conductance = 0.0;    // the largest conductance [W/K]
};

/// The third pass: the block's results into the part's accumulators (particle i at
/// accumulators[i - lo]). Row i's sums stay in `ai` while the row lasts (`row`: its
/// particle), partner j's are added one by one. kPlastic: the block has plastic work to sum.
template <int D, bool kPlastic, class Acc>
void scatter_slots(const PairSlots<D>& slots, std::uint32_t k0, int count,
                   const PairBlock<D>& block, Acc* accumulators, std::uint32_t lo, Acc& row_sums,
                   std::uint32_t& row, BlockSums& sums) {
  // restrict: the accumulators' stores do not alias the block, so loads need not wait
  const PairBlock<D>& __restrict blk = block;
  Acc* __restrict acc = accumulators;
  const std::uint32_t* __restrict pair_row = slots.row;
  const std::uint32_t* __restrict partners = slots.partner;
  Acc ai = row_sums;
  BlockSums t = sums;
  {  // the block's sums (a vectorised reduction)
    double elastic = 0.0, friction = 0.0, damping = 0.0, stiffness = 0.0, plastic = 0.0;
    double touching = 0.0, ratio = t.overlap_ratio, conductance = t.conductance;
#pragma omp simd reduction(+ : elastic, friction, damping, stiffness, plastic, touching) \
    reduction(max : ratio, conductance)
    for (int l = 0; l < count; ++l) {
      elastic += blk.elastic[l];
      friction += blk.friction[l];
      damping += blk.damping[l];
      stiffness += blk.stiffness[l];
      if constexpr (kPlastic) plastic += blk.plastic[l];
      touching += blk.touching[l];
      ratio = std::max(ratio, blk.overlap_ratio[l]);
      conductance = std::max(conductance, blk.conductance[l]);
    }
    t.elastic += elastic;
    t.friction += friction;
    t.damping += damping;
    t.stiffness += stiffness;
    t.plastic += plastic;
    t.touching += touching;
    t.overlap_ratio = ratio;
    t.conductance = conductance;
  }
  const std::uint32_t* __restrict offsets = slots.offsets;
  const std::uint32_t k_end = k0 + count;
#if defined(__AVX512F__)
  {
    // An accumulator is one cache line of 8 doubles: f, torque, heat rate, heat (in 2D 5 of
    // them and padding). Each slot's two rows are transposed out of the block's columns, 8
    // slots at a time, and added with one vector operation each.
    static_assert(sizeof(Acc) == 8 * sizeof(double) && alignof(Acc) == 64, "Acc: one line");
    constexpr int W = D + kSpinComponents<D> + 2;  // doubles used
    const __m512d zero = _mm512_setzero_pd();
    double* sums_i = reinterpret_cast<double*>(&ai);
    __m512d vi = _mm512_loadu_pd(sums_i);
    for (int l0 = 0; l0 < count; l0 += 8) {  // (columns hold 64 slots: l0 + 8 <= 64)
      const __m512d flow = _mm512_load_pd(blk.heat_flow + l0);
      __m512d ri[8], rj[8];
      for (int a = 0; a < D; ++a) {
        ri[a] = _mm512_load_pd(blk.force[a] + l0);
        rj[a] = _mm512_sub_pd(zero, ri[a]);
      }
      for (int c = 0; c < kSpinComponents<D>; ++c) {
        ri[D + c] = _mm512_load_pd(blk.torque_i[c] + l0);
        rj[D + c] = _mm512_load_pd(blk.torque_j[c] + l0);
      }
      ri[W - 2] = _mm512_sub_pd(zero, flow);
      rj[W - 2] = flow;
      ri[W - 1] = _mm512_load_pd(blk.heat_i + l0);
      rj[W - 1] = _mm512_load_pd(blk.heat_j + l0);
      for (int c = W; c < 8; ++c) ri[c] = rj[c] = zero;  // (2D: the padding gets 0)
      transpose8(ri);
      transpose8(rj);
      const int m_end = std::min(8, count - l0);
      for (int m = 0; m < m_end; ++m) {
        const std::uint32_t k = k0 + l0 + m;
        if (const std::uint32_t i = pair_row[k]; i != row) {  // a new row starts
          double* a = reinterpret_cast<double*>(&acc[row - lo]);
          _mm512_store_pd(a, _mm512_add_pd(_mm512_load_pd(a), vi));
          vi = zero;
          row = i;
        }
        vi = _mm512_add_pd(vi, ri[m]);
        double* aj = reinterpret_cast<double*>(&acc[partners[k] - lo]);
        _mm512_store_pd(aj, _mm512_add_pd(_mm512_load_pd(aj), rj[m]));
      }
    }
    _mm512_storeu_pd(sums_i, vi);
    row_sums = ai;
    sums = t;
    return;
  }
#endif
  for (std::uint32_t i = pair_row[k0], k = k0; k < k_end; ++i) {
    if (i != row) {  // a new row starts
      acc[row - lo].add(ai);
      ai = Acc{};
      row = i;
    }
    const std::uint32_t row_end = std::min(offsets[i + 1], k_end);
    for (; k < row_end; ++k) {
      const int l = static_cast<int>(k - k0);
      Acc& aj = acc[partners[k] - lo];
      for (int a = 0; a < D; ++a) {
        ai.f[a] += blk.force[a][l];
        aj.f[a] -= blk.force[a][l];
      }
      if constexpr (D == 3) {
        for (int a = 0; a < 3; ++a) {
          ai.torque[a] += blk.torque_i[a][l];
          aj.torque[a] += blk.torque_j[a][l];
        }
      } else {
        ai.torque += blk.torque_i[0][l];
        aj.torque += blk.torque_j[0][l];
      }
      ai.heat_rate -= blk.heat_flow[l];
      aj.heat_rate += blk.heat_flow[l];
      ai.heat_pending += blk.heat_i[l];
      aj.heat_pending += blk.heat_j[l];
    }
  }
  row_sums = ai;
  sums = t;
}

}  // namespace

template <int D>
void Simulation<D>::pack_records(double dt) {
  auto& p = particles;
  const long n = static_cast<long>(p.size());
  const std::uint8_t* flags = p.flags.data();
  const int* material = p.material.data();
  m_hot.resize(n);
  // raw pointers: through the vectors, every store would make GCC reload their data
  // pointers (a double store may alias them)
  Hot* __restrict hot = m_hot.data();
  Vec<D>* __restrict x = p.x.data();
  Vec<D>* __restrict v = p.v.data();
  Spin<D>* __restrict w = p.w.data();
  const Vec<D>* __restrict f = p.f.data();
  const Spin<D>* __restrict torque = p.torque.data();
  const double* __restrict mass = p.mass.data();
  const double* __restrict inertia = p.inertia.data();
  const double* __restrict radius = p.radius.data();
  const double* __restrict temperature = p.temperature.data();
  bool any_fixed = false, moved = m_list.built_for() != p.size();
  int mat_lo = std::numeric_limits<int>::max(), mat_hi = std::numeric_limits<int>::lowest();
  const int nt = thread_count();
  const bool check_list = !moved;
  thread_split(nt);
  // each thread the rows that it reduced in the last evaluation
  const bool by_parts = passes_by_parts(nt);
  // clang-format off
#pragma omp parallel num_threads(nt) if (nt > 1) reduction(|| : any_fixed, moved) \
    reduction(min : mat_lo) reduction(max : mat_hi)
  // clang-format on
  {
    const int thread = nt > 1 ? omp_get_thread_num() : 0;
    for (RowSlice sl; next_thread_rows(thread, by_parts, sl);)
      for (std::uint32_t i = sl.lo; i < sl.hi; ++i) {
        const bool fixed = flags[i] & kFixedMotion;
        Vec<D> xi = x[i], vi = v[i];
        Spin<D> wi = w[i];
        if (dt > 0.0 && !fixed) {  // first half-kick and drift
          vi += (0.5 * dt / mass[i]) * f[i];
          wi += (0.5 * dt / inertia[i]) * torque[i];
          xi += dt * vi;
          v[i] = vi;
          w[i] = wi;
          x[i] = xi;
        }
        Hot& h = hot[i];
        h.x = xi;
        h.r = radius[i];
        h.v = vi;
        h.temperature = temperature[i];
        h.w = wi;
        h.mass = mass[i];
        any_fixed = any_fixed || fixed;
        mat_lo = std::min(mat_lo, material[i]);
        mat_hi = std::max(mat_hi, material[i]);
        moved = moved || (check_list && m_list.moved_too_far(i, xi, h.r));
      }
  }
  m_list_outdated = moved;
  m_any_fixed_motion = any_fixed;
  m_single_material = n > 0 && mat_lo == mat_hi ? mat_lo : -1;
  m_records_current = true;
}

template <int D>
typename Simulation<D>::Acc* Simulation<D>::thread_accumulators(int part) {
  auto& acc_vec = m_acc[part];
  const std::size_t covered = m_acc_hi[part] - m_acc_lo[part];
  // the reduction zeroes what it reads; zeroed here only when new, or when the last
  // evaluation did not end in a reduction
  if (acc_vec.size() != covered)
    acc_vec.assign(covered, Acc{});
  else if (!m_acc_reusable)
    std::fill(acc_vec.begin(), acc_vec.end(), Acc{});
  return acc_vec.data();
}

template <int D>
void Simulation<D>::pair_kernel(double dt) {
  if (!m_records_current) pack_records(0.0);
  const bool any_fixed = m_any_fixed_motion;
  const int single = m_single_material;
  if (reference_kernels())
    pair_kernel_reference(dt, any_fixed);
  else
    with_law(materials.single_law(), [&]<class Law>() {
      if (single >= 0)
        any_fixed ? pair_kernel_chunked<Law, false, true>(dt, single)
                  : pair_kernel_chunked<Law, false, false>(dt, single);
      else
        any_fixed ? pair_kernel_chunked<Law, true, true>(dt, single)
                  : pair_kernel_chunked<Law, true, false>(dt, single);
    });
  for (const Tally& tl : m_tally) {
    m_stats.particle_contacts += tl.contacts;
    m_stats.max_overlap_ratio = std::max(m_stats.max_overlap_ratio, tl.max_overlap_ratio);
  }
}

template <int D>
template <class Law, bool kPerPair, bool kAnyFixed>
void Simulation<D>::pair_kernel_chunked(double dt, int single_material) {
  auto& p = particles;
  const int nt = m_threads, np = static_cast<int>(m_acc.size());
  const std::uint32_t* offsets = m_list.offsets().data();
  const std::uint32_t* partners = m_list.partners().data();
  const std::uint32_t* pair_row = m_pair_row.data();
  const HeatRouting heat = params.heat_routing();
  const int n_mat = materials.size();
  const PairConstants* table = m_pair_table.data();  // (compute_forces fills it)
  const PairConstants cp = kPerPair ? PairConstants{} : table[single_material * (n_mat + 1)];
  PairSlots<D> slots;
  slots.offsets = offsets;
  slots.row = pair_row;
  slots.partner = partners;
  slots.particle = m_hot.data();
  slots.flags = p.flags.data();
  slots.material = p.material.data();
  slots.table = table;
  slots.n_mat = n_mat;
  slots.use_history(m_list.history());
  if (m_blocks.size() < static_cast<std::size_t>(nt)) m_blocks.resize(nt);
  const bool prefetch = p.size() >= kPrefetchParticles;
  m_part_queues.reset(nt, np / nt);  // thread t's own parts first, then the others' last

#pragma omp parallel num_threads(nt) if (nt > 1)
  {
    const int t = omp_get_thread_num();
    // first the thread's wall slots (static: its own particles); the queues then balance
    // the threads over the pair kernel's parts
    walls_of_thread(t, dt);
    PairBlock<D>& blk = m_blocks[t];
    for (int part; (part = m_part_queues.take(t)) >= 0;) {
      Acc* acc = thread_accumulators(part);  // particle i at acc[i - lo]
      const std::uint32_t lo = m_acc_lo[part];
      const std::uint32_t k_begin = offsets[m_row_split[part]];
      const std::uint32_t k_end = offsets[m_row_split[part + 1]];
      BlockSums sums;
      Acc ai{};  // row i's sums while the row lasts
      std::uint32_t row = k_begin < k_end ? pair_row[k_begin] : 0;

      for (std::uint32_t k0 = k_begin; k0 < k_end; k0 += kPairChunk) {
        const int count = static_cast<int>(std::min<std::uint32_t>(kPairChunk, k_end - k0));
        // the next chunk's partners, in two halves between the passes (one burst of ~200
        // prefetches: 113 against 108 ns per particle-step in cell order at 1e6)
        const std::uint32_t pf = k0 + count, pf_mid = std::min(k_end, pf + kPairChunk / 2),
                            pf_end = std::min(k_end, pf + kPairChunk);
        if (prefetch) {  // (braces: clang-format would indent the comment below as a body)
          prefetch_partners<D>(partners, slots.particle, acc, lo, pf, pf_mid);
        }
        // the law on every slot of the chunk; results kept where the pair touches
#if defined(__AVX512F__)
        if constexpr (!kAnyFixed)
          gather_slots_vector<D, Law::kConstants, kPerPair>(slots, k0, count, blk);
        else
#endif
          gather_slots<D, Law::kConstants, kPerPair, kAnyFixed>(slots, k0, count, blk);
        if (prefetch) prefetch_partners<D>(partners, slots.particle, acc, lo, pf_mid, pf_end);
        evaluate_slots<Law, D, kPerPair>(slots, k0, count, cp, heat, dt, blk);
        scatter_slots<D, Law::kPlastic>(slots, k0, count, blk, acc, lo, ai, row, sums);
      }
      if (k_begin < k_end) acc[row - lo].add(ai);
      Tally tl{};
      tl.elastic = sums.elastic;
      tl.friction = sums.friction;
      tl.damping = sums.damping;
      tl.stiffness = sums.stiffness;
      tl.plastic = sums.plastic;
      tl.contacts = static_cast<long>(sums.touching);
      tl.max_overlap_ratio = sums.overlap_ratio;
      tl.max_conductance = sums.conductance;
      m_tally[part] = tl;
    }
  }
}

template <int D>
void Simulation<D>::pair_kernel_reference(double dt, bool any_fixed) {
  auto& p = particles;
  const int nt = m_threads, np = static_cast<int>(m_acc.size());
  const std::uint32_t* offsets = m_list.offsets().data();
  const std::uint32_t* partners = m_list.partners().data();
  ContactHistoryColumns<D>& history = m_list.history();
  const bool rolling = params.contact.rolling_resistance;
  const HeatRouting route = params.heat_routing();
  const int* material = p.material.data();
  const int n_mat = materials.size();
  const Hot* hot = m_hot.data();
  const PairConstants* table = m_pair_table.data();  // (compute_forces fills it)

  m_part_queues.reset(nt, np / nt);  // as in the vector kernel

#pragma omp parallel num_threads(nt) if (nt > 1)
  {
    const int t = omp_get_thread_num();
    walls_of_thread(t, dt);  // (as in the vector kernel)
    for (int part; (part = m_part_queues.take(t)) >= 0;) {
      Acc* acc = thread_accumulators(part);  // particle i at acc[i - lo]
      const std::uint32_t lo = m_acc_lo[part];
      Tally tl{};
      for (std::uint32_t i = m_row_split[part]; i < m_row_split[part + 1]; ++i) {
        const Hot hi = hot[i];
        const bool held_i = any_fixed && p.fixed_motion(i);
        Acc ai{};
        for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
          const std::uint32_t j = partners[k];
          const Hot& hj = hot[j];
          const ContactHistory<D> h0 = history.get(k);
          const double r_sum = hi.r + hj.r;
          const Vec<D> d = hj.x - hi.x;
          const bool touching = norm2(d) < r_sum * r_sum;
          if (!touching && !h0.active()) {
            history.contact_radius()[k] = 0.0;  // (apart: no conductance)
            continue;
          }
          const bool held_j = any_fixed && p.fixed_motion(j);
          const PairConstants& q = table[material[i] * n_mat + material[j]];
          PairLane<D> c = pair_lane(hi, hj, held_i, held_j, h0);
          with_law(materials.pair(material[i], material[j]).law,
                   [&]<class Law>() { evaluate_lane<Law, D>(c, q, dt); });
          RollingInput<D> roll;
          if (rolling) roll = {hi.w - hj.w, rolling_inertia(i, j, held_i, held_j)};
          ContactHistory<D> h;
          const ContactBooking<D> b =
              book_lane(c, touching, q, route, rolling ? &roll : nullptr, dt, h);
          history.set(k, h);
          Acc& aj = acc[j - lo];
          ai.f += b.force;
          aj.f -= b.force;
          ai.torque += b.torque_i;
          aj.torque += b.torque_j;
          const double flow = b.conductance * (hi.temperature - hj.temperature);  // i -> j [W]
          ai.heat_rate -= flow;
          aj.heat_rate += flow;
          ai.heat_pending += b.heat_i;
          aj.heat_pending += b.heat_j;
          tl.add(b);
          if (touching) {
            ++tl.contacts;
            tl.max_overlap_ratio = std::max(tl.max_overlap_ratio, c.delta / std::min(hi.r, hj.r));
          }
        }
        acc[i - lo].add(ai);
      }
      m_tally[part] = tl;
    }
  }
}

template void Simulation<2>::pair_kernel(double);
template void Simulation<3>::pair_kernel(double);
template void Simulation<2>::pack_records(double);
template void Simulation<3>::pack_records(double);

}  // namespace tdem
