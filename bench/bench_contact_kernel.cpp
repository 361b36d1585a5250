// Micro benchmark of tdem::evaluate_contact (the Hertz-Mindlin kernel with damping,
// Coulomb friction, conduction and frictional heat), in ns per contact. A fixed pool of
// contacts with varied geometry and kinematics is evaluated in a loop, each with its own
// history, so the branches (stick/slip) and the memory traffic of the history resemble a
// pair loop's.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "tdem/contact/hertz_mindlin.hpp"
#include "tdem/core/rng.hpp"
#include "tdem/sim/pair_chunk.hpp"

namespace {

template <int D>
struct Pool {
  std::vector<tdem::ContactInput<D>> inputs;
  std::vector<tdem::ContactHistory<D>> history;
  tdem::PairParams pair;
  tdem::ContactOptions options;
};

template <int D>
Pool<D> make_pool(std::size_t n, bool friction) {
  Pool<D> pool;
  tdem::Rng rng(42);
  pool.pair.e_star = 1.1e11;
  pool.pair.g_star = 4.3e10;
  pool.pair.beta = -0.215;  // e = 0.5
  pool.pair.friction = friction ? 0.3 : 0.0;
  pool.pair.conductivity = 80.0;
  pool.options.rolling_resistance = false;
  for (std::size_t k = 0; k < n; ++k) {
    tdem::ContactInput<D> in{};
    tdem::Vec<D> dir;
    for (int d = 0; d < D; ++d) dir[d] = rng.uniform(-1.0, 1.0);
    in.n = dir / tdem::norm(dir);
    in.r_i = 0.5e-3 * rng.uniform(0.8, 1.2);
    in.r_j = 0.5e-3 * rng.uniform(0.8, 1.2);
    in.r_eff = in.r_i * in.r_j / (in.r_i + in.r_j);
    in.delta = 1e-6 * rng.uniform(0.1, 2.0);
    in.m_eff = 2e-6;
    for (int d = 0; d < D; ++d) in.v_rel[d] = rng.uniform(-0.5, 0.5);
    if constexpr (D == 3) {
      for (int d = 0; d < 3; ++d) {
        in.w_i[d] = rng.uniform(-50.0, 50.0);
        in.w_j[d] = rng.uniform(-50.0, 50.0);
      }
    } else {
      in.w_i = rng.uniform(-50.0, 50.0);
      in.w_j = rng.uniform(-50.0, 50.0);
    }
    pool.inputs.push_back(in);
  }
  pool.history.resize(n);
  return pool;
}

template <int D>
void evaluate_contacts(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Pool<D> pool = make_pool<D>(n, state.range(1) != 0);
  const double dt = 1e-7;
  for (auto _ : state) {
    double sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const auto out =
          tdem::evaluate_contact(pool.inputs[k], pool.pair, pool.options, pool.history[k], dt);
      sum += out.normal_force + out.conductance;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
  state.counters["ns_per_contact"] = benchmark::Counter(
      static_cast<double>(state.iterations() * n),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}

/// The vectorised law of the pair kernel (tdem::evaluate_slots) alone: one chunk's inputs,
/// evaluated over `slots` list slots of history columns (64: all in L1; 2^17: the history
/// streams from memory as in the reference benchmark). Every pair touches.
template <int D>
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
  history.assign_empty(n_slots);
  tdem::PairSlots<D> slots{};
  slots.use_history(history);
  tdem::PairParams pair;
  pair.e_star = 1.1e11;
  pair.g_star = 4.3e10;
  pair.beta = -0.215;  // e = 0.5
  pair.friction = 0.3;
  pair.conductivity = 80.0;
  const auto params = tdem::PairChunkParams::of(pair, tdem::ContactOptions{});
  const double dt = 1e-7;
  for (auto _ : state) {
    for (std::size_t k0 = 0; k0 < n_slots; k0 += N)
      tdem::evaluate_slots<D, false>(slots, static_cast<std::uint32_t>(k0), N, params, 1.0, 0.0, dt,
                                     *blk);
    benchmark::DoNotOptimize(blk->force[0][0]);
  }
  state.counters["ns_per_contact"] = benchmark::Counter(
      static_cast<double>(state.iterations() * n_slots),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}

}  // namespace

// args: list slots (multiple of 64)
BENCHMARK(evaluate_chunks<3>)->Arg(64)->Arg(1 << 17);
BENCHMARK(evaluate_chunks<2>)->Arg(64)->Arg(1 << 17);

// args: contacts in the pool, friction on (1) / off (0)
BENCHMARK(evaluate_contacts<3>)->Args({1 << 14, 1})->Args({1 << 14, 0})->Args({1 << 20, 1});
BENCHMARK(evaluate_contacts<2>)->Args({1 << 14, 1})->Args({1 << 20, 1});

BENCHMARK_MAIN();
