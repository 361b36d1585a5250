#pragma once
// A spatial order of the particles: sorted by the cell of a grid (x fastest, then y, then
// z), so that neighbours in space are close in memory. The engine's pair loop reads the
// records of both particles of every pair; in random order at 1e6 particles those reads miss
// the caches and a step costs several times more (docs/BENCHMARKS.md, "Scaling in N").
#include <cstdint>
#include <vector>

#include "tdem/core/vec.hpp"

namespace tdem {

/// The permutation that sorts positions x [m] by grid cell of edge `cell` [m] (> 0): entry k
/// is the index of the particle that goes to place k. Stable: particles of one cell keep
/// their order, so sorted input stays as it is.
template <int D>
std::vector<std::uint32_t> spatial_order(const std::vector<Vec<D>>& x, double cell);

}  // namespace tdem
