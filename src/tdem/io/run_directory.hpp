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
  /// tdem wrote there (snapshots, energy.csv, probes.csv, run.log, summary.json,
  /// scenario.resolved.toml, leftover .*.tmp) and leaves anything else alone.
  static RunDirectory create(const std::string& dir, bool force);

  const std::filesystem::path& path() const { return m_path; }

  /// Writes DIR/name atomically (DIR/.name.tmp, then rename).
  void write_file(const std::string& name, std::string_view content) const;

 private:
  explicit RunDirectory(std::filesystem::path p) : m_path(std::move(p)) {}
  std::filesystem::path m_path;
};

/// Writes target atomically through a temporary file beside it.
void write_file_atomically(const std::filesystem::path& target, std::string_view content);

/// True for the names of files that `tdem run` writes.
bool is_run_output_name(const std::string& filename);

}  // namespace tdem::io
