#pragma once
// A spatial order of the particles: sorted by the cell of a grid (x fastest, then y, then
// z), so that neighbours in space are close in memory. The engine's pair loop reads the
// records of both particles of every pair; in random order at 1e6 particles those reads miss
// the caches and a step costs several times more (docs/BENCHMARKS.md, "Scaling in N").
#include <cstdint>
#include <vector>

#include "tdem/core/vec.hpp"

namespace tdem {

/// The edge of the grid that scenario runs sort their particles by [m], for a largest radius
/// r_max [m]. A pair (i, j > i) of the half list has j at most about 2 r_max + skin further
/// along the slowest axis, so the partners of a row lie within that many cell layers of it,
/// and the window of records the pair loop touches grows with the layers' thickness.
/// Cells of edge r_max (at most a few particles each, rows of cells along x) keep that
/// window close to the interaction range; cells of the neighbour grid's size (2 r_max +
/// skin) double it: 114 against 103 ns per particle-step at 1e6 spheres
/// (docs/BENCHMARKS.md, "Scaling in N").
inline double spatial_order_cell(double r_max) {
  return r_max;
}

/// The permutation that sorts positions x [m] by grid cell of edge `cell` [m] (> 0): entry k
/// is the index of the particle that goes to place k. Stable: particles of one cell keep
/// their order, so sorted input stays as it is.
template <int D>
std::vector<std::uint32_t> spatial_order(const std::vector<Vec<D>>& x, double cell);

}  // namespace tdem
