// Coupled stepping (mechanics + conduction + frictional heat) of a dense polydisperse 2D
// compact of ~100,000 disks in a box of four walls (bench/bench_scenes.hpp:
// build_compact_2d). Reports particle-steps/s and ns per contact = wall clock of the
// stepping loop / ((particle + wall contacts) x steps).
//
//   bench_compact_2d [--columns C] [--rows R] [--warmup W] [--steps S] [--blocks B]
//                    [--threads T] [--order lattice|shuffled|morton|cells]
//
// Defaults: 320 x 313 = 100,160 disks, 500 warm-up steps (the lattice's initial overlaps
// relax: the compact settles into the walls), then 5 timed blocks of 200 steps; 1 thread;
// lattice order. The figure is the fastest block (the machine may be shared); the median
// is printed beside it.
#include <cstdlib>
#include <cstring>
#include <string>

#include "bench_scenes.hpp"

int main(int argc, char** argv) {
  using namespace tdem;
  using namespace tdem::bench;
  int columns = 320, rows = 313, threads = 1, blocks = 5;
  long warmup = 500, steps = 200;
  Order order = Order::lattice;
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string key = argv[a], value = argv[a + 1];
    if (key == "--columns")
      columns = std::atoi(value.c_str());
    else if (key == "--rows")
      rows = std::atoi(value.c_str());
    else if (key == "--warmup")
      warmup = std::atol(value.c_str());
    else if (key == "--steps")
      steps = std::max(1L, std::atol(value.c_str()));
    else if (key == "--blocks")
      blocks = std::max(1, std::atoi(value.c_str()));
    else if (key == "--threads")
      threads = std::max(1, std::atoi(value.c_str()));
    else if (key == "--order")
      order = value == "shuffled" ? Order::shuffled
              : value == "morton" ? Order::morton
              : value == "cells"  ? Order::cells
                                  : Order::lattice;
    else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      return 2;
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  Simulation<2> sim;
  build_compact_2d(sim, columns, rows, order, threads);
  const double setup_s = seconds_since(t0);
  const auto n = static_cast<double>(sim.particles.size());
  const long contacts_setup = sim.stats().particle_contacts;
  sim.run(warmup);
  const long builds0 = sim.neighbor_list().builds();
  std::vector<double> block_s, block_cpu;
  double contacts = 0.0, wall_contacts = 0.0;
  for (int b = 0; b < blocks; ++b) {
    const auto tb = std::chrono::steady_clock::now();
    const double cb = cpu_seconds();
    sim.run(steps);
    block_s.push_back(seconds_since(tb));
    block_cpu.push_back(cpu_seconds() - cb);
    contacts += static_cast<double>(sim.stats().particle_contacts) / blocks;
    wall_contacts += static_cast<double>(sim.stats().wall_contacts) / blocks;
  }
  std::vector<double> sorted = block_s;
  std::sort(sorted.begin(), sorted.end());
  const double best = sorted.front(), median = sorted[sorted.size() / 2];
  const double ds = static_cast<double>(steps);
  const double cpu = *std::min_element(block_cpu.begin(), block_cpu.end());
  const double mean_t = [&] {
    double s = 0.0;
    for (double t : sim.particles.temperature) s += t;
    return s / n;
  }();

  std::printf("bench_compact_2d: %.0f disks (%s order), %d thread(s)\n", n, order_name(order),
              threads);
  std::printf("setup %.2f s; contacts at setup %ld, after %ld warm-up steps %.0f (+ %.0f wall)\n",
              setup_s, contacts_setup, warmup, contacts, wall_contacts);
  std::printf("listed pairs %zu; neighbour-list rebuilds in the timed steps %ld\n",
              sim.neighbor_list().pairs(), sim.neighbor_list().builds() - builds0);
  std::printf("timed: %d blocks of %ld steps; fastest %.3f s, median %.3f s\n", blocks, steps, best,
              median);
  std::printf("particle-steps/s %.3g (median %.3g)\n", n * ds / best, n * ds / median);
  std::printf("ns per particle-step %.1f; ns per contact %.1f (median %.1f)\n",
              1e9 * best / (n * ds), 1e9 * best / ((contacts + wall_contacts) * ds),
              1e9 * median / ((contacts + wall_contacts) * ds));
  std::printf("mean temperature %.4f K; energy closure error %.3e J; peak RSS %.0f MB\n", mean_t,
              sim.closure_error(), peak_rss_bytes() / 1e6);
  std::printf("fastest block's process CPU time %.3f s (%.1f ns per contact; all threads)\n", cpu,
              1e9 * cpu / ((contacts + wall_contacts) * ds));
  std::printf(
      "csv,n,threads,contacts,wall_contacts,best_s,steps,particle_steps_per_s,ns_per_contact,"
      "cpu_s\n");
  std::printf("csv,%.0f,%d,%.0f,%.0f,%.4f,%ld,%.4g,%.2f,%.4f\n", n, threads, contacts,
              wall_contacts, best, steps, n * ds / best,
              1e9 * best / ((contacts + wall_contacts) * ds), cpu);
  return 0;
}
