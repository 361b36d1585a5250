#pragma once
// The output folder of a run (`tdem run --out DIR`). Nothing already there is overwritten
// silently: an existing non-empty folder is refused unless --force, and every file is
// written to DIR/.name.tmp first and then renamed, so a reader never sees half a file.
#include <filesystem>
#include <string>
#include <string_view>

namespace tdem::io {

class RunDirectory {
 public:
  /// Throws InputError (key "--out") when dir cannot be used: it is a file, or an existing
  /// non-empty folder and force is false. Creates nothing.
  static void check(const std::string& dir, bool force);

  /// Creates the folder (with parents). With force, removes the files an earlier run of
  /// tdem wrote there (is_run_output_name: CSV and VTK snapshots, particles.pvd, walls.pvd,
  /// energy.csv, probes.csv, run.log, plots.log, summary.json, scenario.resolved.toml,
  /// leftover .*.tmp; and the figures in figures/, is_figure_name, that folder too when
  /// that empties it) and leaves anything else alone.
  static RunDirectory create(const std::string& dir, bool force);

  const std::filesystem::path& path() const { return m_path; }

  /// Writes DIR/name atomically (DIR/.name.tmp, then rename); throws OutputError.
  void write_file(const std::string& name, std::string_view content, bool durable = false) const;
  /// An existing run folder, for --resume (nothing is removed). Throws InputError when
  /// it is not a folder.
  static RunDirectory open_existing(const std::string& dir);

 private:
  explicit RunDirectory(std::filesystem::path p) : m_path(std::move(p)) {}
  std::filesystem::path m_path;
};

/// A file written in pieces, atomically: the pieces go to the temporary file beside target
/// (.name.tmp); commit() renames it to target (durable: after an fsync, for checkpoints).
/// Destroyed without commit() (an exception on the way), it removes the temporary file and
/// target is left as it was. Throws OutputError naming the file and the system's reason.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::filesystem::path target, bool durable = false);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void write(std::string_view piece);
  void commit();

 private:
  [[noreturn]] void fail(const std::string& what, int err);
  std::filesystem::path m_target, m_tmp;
  bool m_durable;
  int m_fd = -1;
};

/// Writes target atomically through a temporary file beside it (durable: fsync before the
/// rename, for checkpoints). Throws OutputError (naming the file and the system's reason)
/// when it cannot; the earlier file of that name is then left as it was.
void write_file_atomically(const std::filesystem::path& target, std::string_view content,
                           bool durable = false);

/// True for the names of files that `tdem run` writes.
bool is_run_output_name(const std::string& filename);

/// True for the names of the PNG figures the plot scripts write (figures/).
bool is_figure_name(const std::string& filename);

/// Removes the regular files in dir whose names is_output accepts (not recursive).
void remove_outputs(const std::filesystem::path& dir, bool (*is_output)(const std::string&));

}  // namespace tdem::io
