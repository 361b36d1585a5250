// How far does a memory-bound particle pass scale from 1 to 2 threads on this machine?
// A pass shaped like the step's records pass (first half-kick, drift, and a 96-byte record
// per particle), without the engine: per particle it reads x, v, w, f, torque (3 doubles
// each) and mass, inertia, radius, temperature, writes x, v, w and the record. The
// particles are split into equal contiguous halves, one per thread, the same halves every
// pass (as the engine's thread_split), so each thread's data stays in its own core's
// caches. On a machine whose cores share a bandwidth limit the 2-thread pass gains less
// than 2x even when the data fits in the caches; the engine's particle passes (records,
// reduction) cannot gain more. See docs/BENCHMARKS.md.
//
//   build/release/bench/bench_stream_pass                # all sizes, 1 and 2 threads
//   build/release/bench/bench_stream_pass --benchmark_filter='stream_pass/21952'
//
// Counters: ns_per_particle = time / n, GB_per_s = bytes moved per pass / time (reads
// plus writes, counting each byte once). line_handover: ns to move one cache line from one
// core to the other (ns_per_handover).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <atomic>
#include <cstddef>
#include <vector>

namespace {

constexpr double kBytesPerParticle = 5 * 24 + 4 * 8 + 3 * 24 + 96;  // read + written [B]

struct alignas(32) Record {  // as PairParticle<3>: x, r, v, T, w, mass
  double x[3], r, v[3], temperature, w[3], mass;
};

struct Particles {
  explicit Particles(std::size_t n)
      : x(3 * n, 0.0),
        v(3 * n, 1.0e-3),
        w(3 * n, 1.0e-2),
        f(3 * n, 1.0e-4),
        torque(3 * n, 1.0e-9),
        mass(n, 3.3e-5),
        inertia(n, 1.3e-11),
        radius(n, 1.0e-3),
        temperature(n, 300.0),
        record(n) {}
  std::vector<double> x, v, w, f, torque, mass, inertia, radius, temperature;
  std::vector<Record> record;
};

// one pass over [lo, hi): the half-kick and drift of dt [s], and the records
void pass(Particles& p, std::size_t lo, std::size_t hi, double dt) {
  double* __restrict x = p.x.data();
  double* __restrict v = p.v.data();
  double* __restrict w = p.w.data();
  const double* __restrict f = p.f.data();
  const double* __restrict torque = p.torque.data();
  const double* __restrict mass = p.mass.data();
  const double* __restrict inertia = p.inertia.data();
  const double* __restrict radius = p.radius.data();
  const double* __restrict temperature = p.temperature.data();
  Record* __restrict rec = p.record.data();
  for (std::size_t i = lo; i < hi; ++i) {
    Record& r = rec[i];
    for (int d = 0; d < 3; ++d) {
      v[3 * i + d] += 0.5 * dt / mass[i] * f[3 * i + d];
      w[3 * i + d] += 0.5 * dt / inertia[i] * torque[3 * i + d];
      x[3 * i + d] += dt * v[3 * i + d];
      r.x[d] = x[3 * i + d];
      r.v[d] = v[3 * i + d];
      r.w[d] = w[3 * i + d];
    }
    r.r = radius[i];
    r.temperature = temperature[i];
    r.mass = mass[i];
  }
}

void stream_pass(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const int nt = static_cast<int>(state.range(1));
  Particles p(n);
  for (auto _ : state) {
#pragma omp parallel num_threads(nt)
    {
      const std::size_t t = omp_get_thread_num();
      pass(p, n * t / nt, n * (t + 1) / nt, 1.0e-7);
    }
    benchmark::ClobberMemory();
  }
  const double items = static_cast<double>(state.iterations()) * static_cast<double>(n);
  using C = benchmark::Counter;  // inverted rate: seconds per particle, printed as ns
  state.counters["ns_per_particle"] = C(items, C::kIsRate | C::kInvert, C::kIs1000);
  state.counters["GB_per_s"] = C(items * kBytesPerParticle * 1e-9, C::kIsRate);
}

// 4,096 (in L2/L3), 21,952 (the LIGGGHTS reference case), 100,000 (beyond the caches)
BENCHMARK(stream_pass)
    ->ArgsProduct({{4096, 21952, 100000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

/// How long does a cache line take to move from one core to another? Two threads hand a
/// counter back and forth (each waits for the other's increment, then increments it): one
/// handover moves the counter's line once. Two cores that share a cache take some tens of
/// ns; cores on separate dies (each with its own L3) take a few hundred, and then every line
/// one thread writes and the other then touches costs that much (docs/BENCHMARKS.md,
/// src/tdem/sim/thread_pages.hpp).
void line_handover(benchmark::State& state) {
  alignas(64) std::atomic<long> counter{0};
  constexpr long kHandovers = 100000;  // per iteration
  if (omp_get_num_procs() < 2) {       // (one core: each handover would wait for a time slice)
    state.SkipWithError("needs two cores");
    return;
  }
  for (auto _ : state) {
    counter.store(0);
#pragma omp parallel num_threads(2)
    {
      const long mine = omp_get_thread_num();  // thread 0 moves even counts, thread 1 odd
      if (omp_get_num_threads() == 2)
        for (long c = mine; c < kHandovers; c += 2) {
          while (counter.load(std::memory_order_acquire) != c) {
          }
          counter.store(c + 1, std::memory_order_release);
        }
    }
  }
  const double handovers = static_cast<double>(state.iterations()) * kHandovers;
  using C = benchmark::Counter;
  state.counters["ns_per_handover"] = C(handovers, C::kIsRate | C::kInvert, C::kIs1000);
}

BENCHMARK(line_handover)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
