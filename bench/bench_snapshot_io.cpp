// Micro benchmarks of the snapshot writers, in ns per particle and MB/s of text (Google
// Benchmark counters): the text is handed on piece by piece as the run's files get it
// (io::write_snapshot_csv, io::write_particles_vtu) but not written to disk. The scene is
// bench/bench_scenes.hpp's dense FCC box (3D, m x m x 2m half-cells, N = m^3) after 5 steps,
// so that velocities, spins and heat rates are not zero.
//
//   snapshot_csv/m/t        snapshot_NNNNNN.csv on t threads
//   particles_vtu/m/t/e     snapshot_NNNNNN.vtu on t threads, e = 0 ASCII, 1 raw binary
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>
#include <utility>

#include "bench_scenes.hpp"
#include "tdem/io/snapshot_csv.hpp"
#include "tdem/io/vtk_writer.hpp"

namespace {

using namespace tdem;
using namespace tdem::bench;

Simulation<3>& fcc(int m, int threads) {
  static std::map<std::pair<int, int>, std::unique_ptr<Simulation<3>>> cache;
  auto& s = cache[{m, threads}];
  if (!s) {
    s = std::make_unique<Simulation<3>>();
    build_fcc_box(*s, m, Order::cells, threads);
    s->run(5);
  }
  return *s;
}

void set_counters(benchmark::State& state, std::size_t particles, std::size_t bytes) {
  const double it = static_cast<double>(state.iterations());
  using C = benchmark::Counter;
  state.counters["ns_per_particle"] =
      C(it * static_cast<double>(particles) * 1e-9, C::kIsRate | C::kInvert);
  state.counters["MB_per_s"] = C(it * static_cast<double>(bytes) * 1e-6, C::kIsRate);
}

void snapshot_csv(benchmark::State& state) {
  const Simulation<3>& sim =
      fcc(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  std::size_t bytes = 0;
  for (auto _ : state) {
    bytes = 0;
    io::write_snapshot_csv<3>(sim, [&](std::string_view piece) {
      bytes += piece.size();
      benchmark::DoNotOptimize(piece.data());
    });
  }
  set_counters(state, sim.particles.size(), bytes);
}

void particles_vtu(benchmark::State& state) {
  const Simulation<3>& sim =
      fcc(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const auto encoding = state.range(2) == 0 ? io::VtkEncoding::ascii : io::VtkEncoding::raw_binary;
  const std::vector<std::string> names{"steel"};
  std::size_t bytes = 0;
  for (auto _ : state) {
    bytes = 0;
    io::write_particles_vtu<3>(sim.particles, sim.time(), encoding, names, sim.thread_count(),
                               [&](std::string_view piece) {
                                 bytes += piece.size();
                                 benchmark::DoNotOptimize(piece.data());
                               });
  }
  set_counters(state, sim.particles.size(), bytes);
}

}  // namespace

BENCHMARK(snapshot_csv)
    ->ArgsProduct({{28, 100}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(particles_vtu)
    ->ArgsProduct({{28, 100}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
