#pragma once
// Particle snapshots as CSV (snapshot_000000.csv, ...). Columns: id, x, y[, z] [m], vx, vy[,
// vz] [m/s], w (2D) or wx, wy, wz [rad/s], radius [m], temperature [K], heat_rate [W],
// material (name). The files load back as a csv particle source.
#include <filesystem>
#include <string>

#include "tdem/io/text_blocks.hpp"
#include "tdem/sim/simulation.hpp"

namespace tdem::io {

/// "snapshot_000042.csv"
std::string snapshot_name(long index);

/// The header line (with newline) for dimension D.
template <int D>
std::string snapshot_header();

/// The snapshot file of the current state, handed to `sink` piece by piece (the rows are
/// formatted on sim.thread_count() threads; the text is the same for any count).
template <int D>
void write_snapshot_csv(const Simulation<D>& sim, const TextSink& sink);

/// The whole snapshot file of the current state.
template <int D>
std::string snapshot_csv(const Simulation<D>& sim);

/// Writes the snapshot to `file` atomically (write_file_atomically's rules), without
/// holding the whole text in memory. Throws OutputError.
template <int D>
void write_snapshot_csv_file(const Simulation<D>& sim, const std::filesystem::path& file);

}  // namespace tdem::io
