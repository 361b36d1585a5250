#pragma once
// VTK output for ParaView: one UnstructuredGrid file (.vtu) of VTK_VERTEX cells per particle
// snapshot, the walls as surfaces (planes clipped to the particles' bounding box, cylinder
// rings), and .pvd collections that list every file with its simulated time. The
// collections are rewritten after each snapshot, so a run cut short still leaves a valid
// series. Every file is written atomically (.name.tmp beside it, then rename).
// docs/OUTPUTS_PLOTS.md describes the contents and how to open them.
#include <filesystem>
#include <string>
#include <vector>

#include "tdem/io/text_blocks.hpp"
#include "tdem/state/particle_store.hpp"
#include "tdem/wall/wall.hpp"

namespace tdem::io {

/// How the data arrays are stored inside a .vtu file.
enum class VtkEncoding {
  /// Text, every double with the shortest digits that round-trip exactly. A file whose data
  /// holds a non-finite value (NaN, inf) is written as raw_binary instead, because VTK's
  /// ASCII reader cannot parse them (such a snapshot is the one a diagnosis needs).
  ascii,
  /// "Appended raw" binary, header_type UInt64, the machine's byte order: about 2.5x
  /// smaller and faster to read.
  raw_binary,
};

/// One dataset of a .pvd collection.
struct PvdEntry {
  double time = 0.0;  ///< simulated time [s]
  std::string file;   ///< path relative to the .pvd file
  template <class Archive>
  void persist(Archive& ar) {
    ar(time, file);
  }
};

/// The text of a .pvd collection (VTKFile type="Collection") listing the entries in order.
std::string pvd_collection(const std::vector<PvdEntry>& entries);

/// The .vtu text of the particles at simulated time `time` [s]. Points are the centres [m]
/// (z = 0 in 2D); point data: radius [m], velocity [m/s] (3 components), angular_velocity
/// [rad/s] (3 components; (0, 0, w) in 2D), temperature [K], heat_rate [W], material (id),
/// id, flags (ParticleFlag bits); field data TimeValue [s]. material_names, when given, are
/// recorded in an XML comment (material id -> name).
template <int D>
std::string particles_vtu(const ParticleStore<D>& particles, double time,
                          VtkEncoding encoding = VtkEncoding::ascii,
                          const std::vector<std::string>& material_names = {});

/// particles_vtu's text handed to `sink` piece by piece, the ASCII arrays formatted on
/// `threads` threads (the text is the same for any count).
template <int D>
void write_particles_vtu(const ParticleStore<D>& particles, double time, VtkEncoding encoding,
                         const std::vector<std::string>& material_names, int threads,
                         const TextSink& sink);

/// The .vtu text of the walls at time `time` [s]: a plane becomes a polygon (3D) or a line
/// segment (2D), the cut of the plane through the particles' bounding box (grown by 5 %)
/// moved along the normal onto the plane; a cylinder becomes rings around its axis plus
/// axial lines over the bounding box's extent along the axis. Cell data per wall: wall_index,
/// material, thermal_condition (0 adiabatic, 1 fixed_temperature, 2 heat_flux), temperature
/// [K] (the set value), heat [J], work [J], contacts, force [N] and velocity [m/s] (3
/// components each); field data TimeValue [s]. Wall names go into an XML comment.
template <int D>
std::string walls_vtu(const std::vector<Wall<D>>& walls, const ParticleStore<D>& particles,
                      double time, VtkEncoding encoding = VtkEncoding::ascii);

/// Writes a series of snapshots into one folder: snapshot_000000.vtu, snapshot_000001.vtu,
/// ... with particles.pvd, and (with walls) walls_000000.vtu, ... with walls.pvd. The
/// index of a snapshot is the number written before it, so it matches the CSV snapshot of
/// the same call when both are written together.
class VtkSeriesWriter {
 public:
  /// Writes into `directory`, creating it (with parents) when missing. Throws
  /// std::runtime_error when it cannot be created.
  explicit VtkSeriesWriter(std::filesystem::path directory,
                           VtkEncoding encoding = VtkEncoding::ascii);

  /// Material names by id, recorded in each particle file (optional).
  void set_material_names(std::vector<std::string> names) { m_material_names = std::move(names); }

  /// Writes snapshot_NNNNNN.vtu (NNNNNN = count()) of the particles at simulated time
  /// `time` [s], its ASCII arrays formatted on `threads` threads, and rewrites
  /// particles.pvd. Returns the file name written. Throws std::runtime_error when a file
  /// cannot be written (the series is left as it was).
  template <int D>
  std::string write(double time, const ParticleStore<D>& particles, int threads = 1);

  /// The same, and also walls_NNNNNN.vtu and walls.pvd.
  template <int D>
  std::string write(double time, const ParticleStore<D>& particles,
                    const std::vector<Wall<D>>& walls, int threads = 1);

  /// Snapshots written so far.
  std::size_t count() const { return m_particles.size(); }
  const std::vector<PvdEntry>& entries() const { return m_particles; }
  const std::filesystem::path& directory() const { return m_directory; }
  VtkEncoding encoding() const { return m_encoding; }

  /// "snapshot_000042.vtu", "walls_000042.vtu"
  static std::string snapshot_file_name(std::size_t index);
  static std::string walls_file_name(std::size_t index);

  /// The series written so far (checkpoints).
  template <class Archive>
  void persist(Archive& ar) {
    ar(m_material_names, m_particles, m_walls);
  }

 private:
  std::filesystem::path m_directory;
  VtkEncoding m_encoding;
  std::vector<std::string> m_material_names;
  std::vector<PvdEntry> m_particles;
  std::vector<PvdEntry> m_walls;
};

}  // namespace tdem::io
