#pragma once
// Triangular-lattice packings of disks for the relaxation verification cases, tests and
// benchmarks: real particles that the engine turns into a contact network (docs/MODEL.md §7.7).
// Row j sits at y = j h (h = l sqrt(3)/2), column i at x = (i + (j mod 2) / 2) l, so that
// every node has six neighbours at distance l, along 0, 60, ..., 300 degrees.
#include <cstddef>
#include <cstdint>

#include "tdem/sim/simulation.hpp"

namespace tdem {

struct TriangularLattice {
  double spacing = 1e-3;      ///< l, centre distance of neighbours [m]
  double radius = 0.5005e-3;  ///< disk radius [m]; > l/2 for contacts (overlap 2R - l)
  int material = 0;
  double temperature = 300.0;  ///< initial temperature [K]
  double radius_spread = 0.0;  ///< radii uniform in R (1 +- spread) [-]
  double jitter = 0.0;         ///< centres moved uniformly by +- jitter l along each axis [-]
  std::uint64_t seed = 1;      ///< for spread and jitter
  bool hold = true;            ///< flag the particles kFixedMotion
};

/// Adds a strip of `rows` rows of `columns` nodes, node (0, 0) at `origin` [m].
/// Returns the index of the first particle added.
std::size_t add_lattice_strip(Simulation<2>& sim, const TriangularLattice& lattice, int columns,
                              int rows, Vec2 origin = Vec2{});

/// Adds every node within patch_radius [m] of `origin`, one node on it (a disk-shaped
/// patch). Returns the index of the particle at the origin.
std::size_t add_lattice_disk(Simulation<2>& sim, const TriangularLattice& lattice,
                             double patch_radius, Vec2 origin = Vec2{});

}  // namespace tdem
