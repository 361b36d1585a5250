#pragma once
// Particle snapshots as CSV (snapshot_000000.csv, ...). Columns: id, x, y[, z] [m], vx, vy[,
// vz] [m/s], w (2D) or wx, wy, wz [rad/s], radius [m], temperature [K], heat_rate [W],
// material (name). The files load back as a csv particle source.
#include <string>

#include "tdem/sim/simulation.hpp"

namespace tdem::io {

/// "snapshot_000042.csv"
std::string snapshot_name(long index);

/// The header line (with newline) for dimension D.
template <int D>
std::string snapshot_header();

/// The whole snapshot file of the current state.
template <int D>
std::string snapshot_csv(const Simulation<D>& sim);

}  // namespace tdem::io
