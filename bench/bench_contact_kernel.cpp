// Micro benchmark of the contact laws (src/tdem/contact/law_*.hpp) as the pair kernel runs
// them, in ns per contact: evaluate_chunks, the four vector loops of evaluate_slots over one
// chunk's inputs and the history columns of `slots` list slots; evaluate_lanes, the scalar
// reference path (evaluate_lane, one contact at a time) over a pool of contacts, each with
// its own history. Both for every registered law on the same contacts.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "tdem/contact/contact_laws.hpp"
#include "tdem/core/rng.hpp"
#include "tdem/sim/pair_chunk.hpp"

namespace {

/// The constants of one material pair of law Law: iron-like Hertz-Mindlin (e = 0.5) or a
/// hysteretic spring of about the same stiffness at these overlaps (k1 = 3e6 N/m, e = 0.5).
template <class Law>
tdem::PairConstants law_constants() {
  tdem::Material m;
  m.youngs_modulus = 2e11;
  m.poisson_ratio = 0.29;
  m.restitution = 0.5;
  m.friction = 0.3;
  m.conductivity = 80.0;
  m.contact_law = *tdem::find_law(Law::kName);
  m.law_values[0] = 3e6;    // loading_stiffness [N/m] (hooke_hysteresis)
  m.law_values[1] = 1.2e7;  // unloading_stiffness [N/m]
  tdem::MaterialTable table;
  table.add(m);
  table.finalize(tdem::DampingModel::calibrated);
  return tdem::PairConstants::of(table.pair(0, 0), tdem::ContactOptions{});
}

/// Law Law's scalar reference path: evaluate_lane on a pool of n contacts (every one
/// touching), each with its own history.
template <class Law, int D>
void evaluate_lanes(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  tdem::Rng rng(42);
  std::vector<tdem::PairLane<D>> pool(n);
  for (auto& c : pool) {
    c = tdem::PairLane<D>{};
    const double ri = 0.5e-3 * rng.uniform(0.8, 1.2), rj = 0.5e-3 * rng.uniform(0.8, 1.2);
    tdem::Vec<D> dir;
    for (int a = 0; a < D; ++a) dir[a] = rng.uniform(-1.0, 1.0);
    dir = dir / tdem::norm(dir);
    const double dist = ri + rj - 1e-6 * rng.uniform(0.1, 2.0);
    for (int a = 0; a < D; ++a) {
      c.d[a] = dist * dir[a];
      c.v_rel[a] = rng.uniform(-0.5, 0.5);
    }
    for (int s = 0; s < tdem::kSpinComponents<D>; ++s) c.w_lever[s] = rng.uniform(-0.05, 0.05);
    c.r_i = ri;
    c.r_j = rj;
    c.m_num = 4e-12;
    c.m_den = 4e-6;
  }
  const tdem::PairConstants q = law_constants<Law>();
  const double dt = 1e-7;
  for (auto _ : state) {
    double sum = 0.0;
    for (auto& c : pool) {
      tdem::PairLane<D> lane = c;
      tdem::evaluate_lane<Law, D>(lane, q, dt);
      // the new history back into the pool's contact (the kernel's read-modify-write)
      for (int a = 0; a < D; ++a) c.xi[a] = lane.xi[a];
      c.a_old = lane.a_old;
      for (int h = 0; h < Law::kHistory; ++h) c.law_history[h] = lane.law_history[h];
      sum += lane.f_n + lane.conductance;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["ns_per_contact"] = benchmark::Counter(
      static_cast<double>(state.iterations() * n),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}

/// The vectorised law of the pair kernel (tdem::evaluate_slots) alone: one chunk's inputs,
/// evaluated over `slots` list slots of history columns (64: all in L1; 2^17: the history
/// streams from memory as in the reference benchmark). Every pair touches.
template <class Law, int D>
void evaluate_chunks(benchmark::State& state) {
  const auto n_slots = static_cast<std::size_t>(state.range(0));
  tdem::Rng rng(7);
  auto blk = std::make_unique<tdem::PairBlock<D>>();
  constexpr int N = tdem::kPairChunk;
  for (int l = 0; l < N; ++l) {
    const double ri = 0.5e-3 * rng.uniform(0.8, 1.2), rj = 0.5e-3 * rng.uniform(0.8, 1.2);
    tdem::Vec<D> dir;
    for (int a = 0; a < D; ++a) dir[a] = rng.uniform(-1.0, 1.0);
    dir = dir / tdem::norm(dir);
    const double dist = ri + rj - 1e-6 * rng.uniform(0.1, 2.0);
    for (int a = 0; a < D; ++a) {
      blk->d[a][l] = dist * dir[a];
      blk->v_rel[a][l] = rng.uniform(-0.5, 0.5);
    }
    for (int s = 0; s < tdem::kSpinComponents<D>; ++s)
      blk->w_lever[s][l] = rng.uniform(-0.05, 0.05);
    blk->r_i[l] = ri;
    blk->r_j[l] = rj;
    blk->m_num[l] = 4e-12;
    blk->m_den[l] = 4e-6;
    blk->touching[l] = 1.0;
    blk->temperature_drop[l] = rng.uniform(-10.0, 10.0);
  }
  tdem::ContactHistoryColumns<D> history;
  history.set_law_columns(Law::kHistory);
  history.assign_empty(n_slots);
  tdem::PairSlots<D> slots{};
  slots.use_history(history);
  const tdem::PairConstants params = law_constants<Law>();
  const tdem::HeatRouting heat;
  const double dt = 1e-7;
  for (auto _ : state) {
    for (std::size_t k0 = 0; k0 < n_slots; k0 += N)
      tdem::evaluate_slots<Law, D, false>(slots, static_cast<std::uint32_t>(k0), N, params, heat,
                                          dt, *blk);
    benchmark::DoNotOptimize(blk->force[0][0]);
  }
  state.counters["ns_per_contact"] = benchmark::Counter(
      static_cast<double>(state.iterations() * n_slots),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}

}  // namespace

using tdem::HertzMindlinLaw;
using tdem::HookeHysteresisLaw;

// args: list slots (multiple of 64)
BENCHMARK(evaluate_chunks<HertzMindlinLaw, 3>)->Arg(64)->Arg(1 << 17);
BENCHMARK(evaluate_chunks<HookeHysteresisLaw, 3>)->Arg(64)->Arg(1 << 17);
BENCHMARK(evaluate_chunks<HertzMindlinLaw, 2>)->Arg(64)->Arg(1 << 17);
BENCHMARK(evaluate_chunks<HookeHysteresisLaw, 2>)->Arg(64)->Arg(1 << 17);

// args: contacts in the pool
BENCHMARK(evaluate_lanes<HertzMindlinLaw, 3>)->Arg(1 << 14);
BENCHMARK(evaluate_lanes<HookeHysteresisLaw, 3>)->Arg(1 << 14);

BENCHMARK_MAIN();
