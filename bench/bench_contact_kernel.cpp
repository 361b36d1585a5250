// Micro benchmark of tdem::evaluate_contact (the Hertz-Mindlin kernel with damping,
// Coulomb friction, conduction and frictional heat), in ns per contact. A fixed pool of
// contacts with varied geometry and kinematics is evaluated in a loop, each with its own
// history, so the branches (stick/slip) and the memory traffic of the history resemble a
// pair loop's.
#include <benchmark/benchmark.h>

#include <vector>

#include "tdem/contact/hertz_mindlin.hpp"
#include "tdem/core/rng.hpp"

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

}  // namespace

// args: contacts in the pool, friction on (1) / off (0)
BENCHMARK(evaluate_contacts<3>)->Args({1 << 14, 1})->Args({1 << 14, 0})->Args({1 << 20, 1});
BENCHMARK(evaluate_contacts<2>)->Args({1 << 14, 1})->Args({1 << 20, 1});

BENCHMARK_MAIN();
