// Micro benchmarks of the engine's whole pair loop over a real neighbour list, in ns per
// contact (Google Benchmark counters), beside bench_contact_kernel's single-contact
// function. The scenes are bench/bench_scenes.hpp's dense FCC box (3D, 6 contacts per
// sphere in the half list, all persistent) and the dense 2D compact; one thread unless
// the name says otherwise.
//
//   step_fcc3d/m        Simulation<3>::step (kick, drift, list check, pair + wall kernel,
//                       conduction, temperature update) on m x m x 2m half-cells (N = m^3)
//   step_fcc3d_mech/m   the same with the thermal update off (conductances still computed)
//   forces_fcc3d/m      Simulation<3>::refresh_forces: gather + pair + wall kernel +
//                       reduction, no integration (it also rebuilds the walls' candidate
//                       lists, an O(N x walls) pass the step does not make)
//   step_compact2d/c    Simulation<2>::step on c x c disks of the 2D compact
//   step_*_threads/../t the 16^3, 28^3, 46^3 and 316^2 steps on t engine threads (wall time)
//
// Counters: ns_per_contact = time / (particle + wall contacts), ns_per_particle = time / N.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <memory>
#include <tuple>
#include <utility>

#include "bench_scenes.hpp"

namespace {

using namespace tdem;
using namespace tdem::bench;

Simulation<3>& fcc(int m, bool thermal, int threads = 1) {
  static std::map<std::tuple<int, bool, int>, std::unique_ptr<Simulation<3>>> cache;
  auto& s = cache[{m, thermal, threads}];
  if (!s) {
    s = std::make_unique<Simulation<3>>();
    build_fcc_box(*s, m, Order::lattice, threads);
    s->params.thermal = thermal;
    s->run(5);  // warm-up
  }
  return *s;
}

Simulation<2>& compact(int c, int threads = 1) {
  static std::map<std::pair<int, int>, std::unique_ptr<Simulation<2>>> cache;
  auto& s = cache[{c, threads}];
  if (!s) {
    s = std::make_unique<Simulation<2>>();
    build_compact_2d(*s, c, c, Order::lattice, threads);
    s->run(200);  // the initial overlaps relax
  }
  return *s;
}

template <int D>
void set_counters(benchmark::State& state, const Simulation<D>& sim) {
  const double contacts =
      static_cast<double>(sim.stats().particle_contacts + sim.stats().wall_contacts);
  const double it = static_cast<double>(state.iterations());
  using C = benchmark::Counter;  // inverted rates: seconds per item, printed as ns
  state.counters["contacts"] = contacts;
  state.counters["ns_per_contact"] = C(it * contacts, C::kIsRate | C::kInvert, C::kIs1000);
  state.counters["ns_per_particle"] =
      C(it * static_cast<double>(sim.particles.size()), C::kIsRate | C::kInvert, C::kIs1000);
}

void step_fcc3d(benchmark::State& state) {
  Simulation<3>& sim = fcc(static_cast<int>(state.range(0)), true);
  for (auto _ : state) sim.step();
  set_counters(state, sim);
}

void step_fcc3d_mech(benchmark::State& state) {
  Simulation<3>& sim = fcc(static_cast<int>(state.range(0)), false);
  for (auto _ : state) sim.step();
  set_counters(state, sim);
}

void forces_fcc3d(benchmark::State& state) {
  Simulation<3>& sim = fcc(static_cast<int>(state.range(0)), true);
  for (auto _ : state) sim.refresh_forces();
  set_counters(state, sim);
}

void step_compact2d(benchmark::State& state) {
  Simulation<2>& sim = compact(static_cast<int>(state.range(0)));
  for (auto _ : state) sim.step();
  set_counters(state, sim);
}

// the same steps on t engine threads (wall time)
void step_fcc3d_threads(benchmark::State& state) {
  Simulation<3>& sim =
      fcc(static_cast<int>(state.range(0)), true, static_cast<int>(state.range(1)));
  for (auto _ : state) sim.step();
  set_counters(state, sim);
}

void step_compact2d_threads(benchmark::State& state) {
  Simulation<2>& sim = compact(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) sim.step();
  set_counters(state, sim);
}

double minimum(const std::vector<double>& v) {
  return *std::min_element(v.begin(), v.end());
}

// m = 16: 4,096 spheres (fits in L2); 28: 21,952 (the LIGGGHTS reference case); 46: 97,336.
// With --benchmark_repetitions=K the "_min" rows are the fastest repetition.
BENCHMARK(step_fcc3d)
    ->Arg(16)
    ->Arg(28)
    ->Arg(46)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", minimum);
BENCHMARK(step_fcc3d_mech)
    ->Arg(28)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", minimum);
BENCHMARK(forces_fcc3d)
    ->Arg(16)
    ->Arg(28)
    ->Arg(46)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", minimum);
// 316 x 316 = 99,856 disks
BENCHMARK(step_compact2d)
    ->Arg(100)
    ->Arg(316)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", minimum);
BENCHMARK(step_fcc3d_threads)
    ->Args({16, 1})
    ->Args({16, 2})
    ->Args({28, 1})
    ->Args({28, 2})
    ->Args({46, 1})
    ->Args({46, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->ComputeStatistics("min", minimum);
BENCHMARK(step_compact2d_threads)
    ->Args({316, 1})
    ->Args({316, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->ComputeStatistics("min", minimum);

}  // namespace

BENCHMARK_MAIN();
