#include "tdem/io/run_directory.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "tdem/core/error.hpp"

namespace tdem::io {

namespace fs = std::filesystem;

bool is_run_output_name(const std::string& f) {
  for (const char* name :
       {"energy.csv", "probes.csv", "run.log", "summary.json", "scenario.resolved.toml",
        "particles.pvd", "walls.pvd", "plots.log", "checkpoint.bin", "checkpoint.trouble.bin"})
    if (f == name) return true;
  if (f.starts_with("snapshot_") && (f.ends_with(".csv") || f.ends_with(".vtu"))) return true;
  if (f.starts_with("walls_") && f.ends_with(".vtu")) return true;
  return f.starts_with(".") && f.ends_with(".tmp");
}

bool is_figure_name(const std::string& f) {
  for (const char* name :
       {"probe_temperatures.png", "temperature_map.png", "energy.png", "systems_side_by_side.png"})
    if (f == name) return true;
  return f.starts_with(".") && f.ends_with(".tmp");
}

void remove_outputs(const fs::path& dir, bool (*is_output)(const std::string&)) {
  std::error_code ec;
  std::vector<fs::path> stale;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && is_output(e.path().filename().string())) stale.push_back(e.path());
  for (const auto& p : stale) fs::remove(p, ec);
}

void RunDirectory::check(const std::string& dir, bool force) {
  if (dir.empty()) throw InputError("", 0, "--out", "the output folder name is empty");
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st)) throw InputError(dir, 0, "--out", "exists and is not a folder");
  if (force) return;
  if (!fs::is_empty(dir, ec) || ec)
    throw InputError(dir, 0, "--out",
                     "the folder exists and is not empty; choose another folder or pass --force "
                     "to replace the outputs of an earlier run there");
}

RunDirectory RunDirectory::create(const std::string& dir, bool force) {
  check(dir, force);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(dir, 0, "--out", "cannot create the folder: " + ec.message());
  if (force) {
    remove_outputs(dir, is_run_output_name);
    const fs::path figures = fs::path(dir) / "figures";
    if (fs::is_directory(figures, ec)) {
      remove_outputs(figures, is_figure_name);
      fs::remove(figures, ec);  // only when it is now empty
    }
  }
  return RunDirectory(fs::path(dir));
}

void RunDirectory::write_file(const std::string& name, std::string_view content,
                              bool durable) const {
  write_file_atomically(m_path / name, content, durable);
}

RunDirectory RunDirectory::open_existing(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(dir, 0, "--resume", "is not a run folder (no such folder)");
  return RunDirectory(fs::path(dir));
}

AtomicFileWriter::AtomicFileWriter(fs::path target, bool durable)
    : m_target(std::move(target)), m_durable(durable) {
  std::string tmp_name = ".";
  tmp_name += m_target.filename().string();
  tmp_name += ".tmp";
  m_tmp = m_target.parent_path() / tmp_name;
  m_fd = ::open(m_tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (m_fd < 0) fail("cannot create " + m_tmp.filename().string(), errno);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (m_fd < 0) return;  // committed, or failed (and cleaned up)
  ::close(m_fd);
  std::error_code ignored;
  fs::remove(m_tmp, ignored);
}

void AtomicFileWriter::fail(const std::string& what, int err) {
  if (m_fd >= 0) ::close(m_fd);
  m_fd = -1;
  std::error_code ignored;
  fs::remove(m_tmp, ignored);
  throw OutputError(fmt::format("cannot write {}: {} ({}); the earlier {} is kept",
                                m_target.string(), what, std::strerror(err),
                                m_target.filename().string()));
}

void AtomicFileWriter::write(std::string_view piece) {
  if (m_fd < 0) throw std::logic_error("AtomicFileWriter::write: the file is closed");
  std::size_t done = 0;
  while (done < piece.size()) {
    const ssize_t n = ::write(m_fd, piece.data() + done, piece.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("writing failed", n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
}

void AtomicFileWriter::commit() {
  if (m_fd < 0) throw std::logic_error("AtomicFileWriter::commit: the file is closed");
  // durable: the data reaches the disk before the rename makes it the file of record
  if (m_durable && ::fsync(m_fd) != 0) fail("flushing to disk failed", errno);
  if (::close(std::exchange(m_fd, -1)) != 0) fail("closing failed", errno);
  if (::rename(m_tmp.c_str(), m_target.c_str()) != 0)
    fail("renaming the temporary file failed", errno);
}

void write_file_atomically(const fs::path& target, std::string_view content, bool durable) {
  AtomicFileWriter file(target, durable);
  file.write(content);
  file.commit();
}

}  // namespace tdem::io
