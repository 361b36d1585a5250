#pragma once
// Scenes shared by the "other benchmarks" (docs/BENCHMARKS.md): a dense 3D FCC box of any
// size (the reference case bench/dense_fcc_thermal.toml scaled in N) and a dense
// polydisperse 2D compact, built directly through Simulation<D>'s public API, plus small
// timing and memory helpers.
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <vector>

#include "tdem/core/rng.hpp"
#include "tdem/neighbor/spatial_order.hpp"
#include "tdem/sim/simulation.hpp"

namespace tdem::bench {

/// Order in which the particles are added to the store (the engine keeps that order).
enum class Order {
  lattice,   ///< lattice loops (x fastest, then y, then z): neighbours close in memory
  shuffled,  ///< a random permutation (as after random insertion and mixing)
  morton,    ///< shuffled, then sorted along a Morton (Z-order) curve of the cell grid
  cells      ///< shuffled, then sorted as scenario runs sort them (spatial_order by cells
             ///< of edge spatial_order_cell(r_max), x fastest)
};

inline const char* order_name(Order o) {
  return o == Order::lattice    ? "lattice"
         : o == Order::shuffled ? "shuffled"
         : o == Order::morton   ? "morton"
                                : "cells";
}

/// The steel of bench/dense_fcc_thermal.toml (softened E, LIGGGHTS damping).
inline Material bench_steel() {
  Material m;
  m.name = "steel";
  m.density = 7800.0;       // [kg/m^3]
  m.youngs_modulus = 2e9;   // [Pa]
  m.poisson_ratio = 0.29;   // [-]
  m.restitution = 0.5;      // [-]
  m.friction = 0.3;         // [-]
  m.conductivity = 80.0;    // [W/(m K)]
  m.specific_heat = 450.0;  // [J/(kg K)]
  return m;
}

/// Interleaves the low 21 bits of three cell coordinates (Z-order key).
inline std::uint64_t morton3(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  auto spread = [](std::uint64_t v) {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  };
  return spread(a) | spread(b) << 1 | spread(c) << 2;
}

/// Permutes `items` (positions first) by `order`; `cell` is the Morton grid's spacing [m]
/// (the neighbour grid's), r_max the largest radius [m] (the engine's sort, cells).
template <int D, class Item>
void reorder(std::vector<Item>& items, Order order, double cell, double r_max, std::uint64_t seed) {
  if (order == Order::lattice) return;
  Rng rng(seed);
  for (std::size_t k = items.size(); k > 1; --k)  // Fisher-Yates
    std::swap(items[k - 1], items[static_cast<std::size_t>(rng.uniform() * k)]);
  if (order == Order::shuffled) return;
  std::vector<std::uint32_t> idx;
  if (order == Order::cells) {  // what ScenarioBuilder does
    std::vector<Vec<D>> x(items.size());
    for (std::size_t k = 0; k < items.size(); ++k) x[k] = items[k].x;
    idx = spatial_order<D>(x, spatial_order_cell(r_max));
  } else {
    std::vector<std::uint64_t> key(items.size());
    for (std::size_t k = 0; k < items.size(); ++k) {
      std::uint64_t c[3] = {0, 0, 0};  // cell coordinates (positions >= -1 cell)
      for (int d = 0; d < D; ++d) c[d] = static_cast<std::uint64_t>(items[k].x[d] / cell + 1.0);
      key[k] = morton3(c[0], c[1], c[2]);
    }
    idx.resize(items.size());
    std::iota(idx.begin(), idx.end(), 0u);
    std::stable_sort(idx.begin(), idx.end(), [&](auto a, auto b) { return key[a] < key[b]; });
  }
  std::vector<Item> sorted;
  sorted.reserve(items.size());
  for (auto k : idx) sorted.push_back(items[k]);
  items.swap(sorted);
}

/// A cubic FCC box like bench/dense_fcc_thermal.toml: cell a = 2.828427 mm, diameter
/// 2.004 mm (every neighbour pair overlaps by 4 um), m x m x 2m half-cells with i + j + k
/// even (N = m^3), six frictional walls overlapping the outer spheres by 4 um, gravity,
/// the bottom fifth at 1000 K and the rest at 300 K, conduction and frictional heat,
/// dt = 2e-7 s, skin 0.4 mm. Returns the simulation, set up.
inline void build_fcc_box(Simulation<3>& sim, int m, Order order, int threads) {
  constexpr double a = 0.002828427;     // cubic cell [m]
  constexpr double r = 0.5 * 0.002004;  // radius [m]
  constexpr double gap = 0.000998;      // wall to outermost centre: R - 4 um [m]
  const int mat = sim.materials.add(bench_steel());
  sim.materials.finalize(DampingModel::liggghts);
  struct Site {
    Vec3 x;
    double temperature;
  };
  std::vector<Site> sites;
  sites.reserve(static_cast<std::size_t>(m) * m * m + 1);
  const int nz = 2 * m;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        if ((i + j + k) % 2) continue;
        const double t = k <= nz / 5 ? 1000.0 : 300.0;  // [K]
        sites.push_back({Vec3{{i * a / 2, j * a / 2, k * a / 2}}, t});
      }
  reorder<3>(sites, order, 2.0 * r + 0.0004, r, 7);
  for (const Site& s : sites) sim.particles.add(s.x, r, mat, s.temperature);
  std::vector<Site>().swap(sites);  // freed before setup: not part of the peak RSS

  const double hi_xy = (m - 1) * a / 2 + gap, hi_z = (nz - 1) * a / 2 + gap;
  auto wall = [&](const char* name, Vec3 point, Vec3 normal) {
    Wall<3> w;
    w.name = name;
    w.point = point;
    w.normal = normal;
    w.material = mat;
    sim.walls.push_back(w);
  };
  wall("x_lo", Vec3{{-gap, 0, 0}}, Vec3{{1, 0, 0}});
  wall("x_hi", Vec3{{hi_xy, 0, 0}}, Vec3{{-1, 0, 0}});
  wall("y_lo", Vec3{{0, -gap, 0}}, Vec3{{0, 1, 0}});
  wall("y_hi", Vec3{{0, hi_xy, 0}}, Vec3{{0, -1, 0}});
  wall("z_lo", Vec3{{0, 0, -gap}}, Vec3{{0, 0, 1}});
  wall("z_hi", Vec3{{0, 0, hi_z}}, Vec3{{0, 0, -1}});

  sim.params.dt = 2e-7;  // [s]
  sim.params.gravity = Vec3{{0, 0, -9.81}};
  sim.params.skin = 0.0004;  // [m]
  sim.params.contact.conduction = true;
  sim.params.frictional_heat = true;
  sim.params.damping_heat = false;
  sim.params.thermal = true;
  sim.params.threads = threads;
  sim.setup();
}

/// The dense 2D compact: a jittered triangular lattice of `columns` x `rows` disks
/// (spacing 1 mm; radii 0.505 mm +- 5 % uniform, so neighbours overlap by up to ~0.1 mm
/// and some pairs are apart; centres moved by +- 1 % of the spacing) of the bench steel,
/// in a box of four walls touching the outer disks, no gravity, conduction and frictional
/// heat, a hot quarter (400 K) in a 300 K bed. dt = 2e-7 s, skin 0.1 mm.
inline void build_compact_2d(Simulation<2>& sim, int columns, int rows, Order order, int threads) {
  constexpr double l = 1e-3;  // lattice spacing [m]
  const double h = l * std::sqrt(3.0) / 2.0;
  const int mat = sim.materials.add(bench_steel());
  sim.materials.finalize(DampingModel::liggghts);
  struct Disk {
    Vec2 x;
    double r;
  };
  std::vector<Disk> disks;
  Rng rng(2026);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      Vec2 x{{(i + 0.5 * (j & 1)) * l, j * h}};
      for (int d = 0; d < 2; ++d) x[d] += 0.01 * l * rng.uniform(-1.0, 1.0);
      disks.push_back({x, 0.505 * l * (1.0 + 0.05 * rng.uniform(-1.0, 1.0))});
    }
  double r_max = 0.0;
  for (const Disk& d : disks) r_max = std::max(r_max, d.r);
  reorder<2>(disks, order, 2.2 * l, r_max, 11);
  Vec2 lo{{1e9, 1e9}}, hi{{-1e9, -1e9}};
  for (const Disk& d : disks) {
    const double t = d.x[0] < 0.5 * columns * l && d.x[1] < 0.5 * rows * h ? 400.0 : 300.0;
    sim.particles.add(d.x, d.r, mat, t);
    for (int k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], d.x[k] - d.r);
      hi[k] = std::max(hi[k], d.x[k] + d.r);
    }
  }
  std::vector<Disk>().swap(disks);
  auto wall = [&](const char* name, Vec2 point, Vec2 normal) {
    Wall<2> w;
    w.name = name;
    w.point = point;
    w.normal = normal;
    w.material = mat;
    sim.walls.push_back(w);
  };
  wall("x_lo", lo, Vec2{{1, 0}});
  wall("x_hi", hi, Vec2{{-1, 0}});
  wall("y_lo", lo, Vec2{{0, 1}});
  wall("y_hi", hi, Vec2{{0, -1}});

  sim.params.dt = 2e-7;    // [s]
  sim.params.skin = 1e-4;  // [m]
  sim.params.contact.conduction = true;
  sim.params.frictional_heat = true;
  sim.params.thermal = true;
  sim.params.threads = threads;
  sim.setup();
}

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// CPU time of this process so far [s] (all threads; with one thread, the wall time less
/// the time the process waited for a core on a shared machine).
inline double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Peak resident set size of this process so far [bytes].
inline double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1024.0 * static_cast<double>(u.ru_maxrss);  // ru_maxrss is in KiB on Linux
}

/// Current resident set size [bytes] (from /proc/self/statm).
inline double current_rss_bytes() {
  long pages_total = 0, pages_resident = 0;
  if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages_total, &pages_resident) != 2) pages_resident = 0;
    std::fclose(f);
  }
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

}  // namespace tdem::bench
