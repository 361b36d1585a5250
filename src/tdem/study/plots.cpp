#include "tdem/study/plots.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>

extern char** environ;

namespace tdem::study {

namespace fs = std::filesystem;

namespace {

/// Spawns argv with stdout and stderr into `log` (or /dev/null when empty) and waits.
int spawn_and_wait(const std::vector<std::string>& argv, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.empty() ? "/dev/null" : log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

}  // namespace

std::optional<fs::path> scripts_dir() {
  std::error_code ec;
  if (const char* env = std::getenv("TDEM_SCRIPTS_DIR"); env && *env) {
    if (fs::is_regular_file(fs::path(env) / "plot_run.py", ec)) return fs::path(env);
    return std::nullopt;
  }
  std::vector<fs::path> candidates;
  if (const fs::path exe = executable_dir(); !exe.empty()) {
    candidates.push_back(exe / ".." / ".." / "scripts");
    candidates.push_back(exe / ".." / "share" / "thermodem" / "scripts");
    candidates.push_back(exe / ".." / "scripts");
  }
  candidates.push_back(fs::path("scripts"));
  for (const fs::path& c : candidates)
    if (fs::is_regular_file(c / "plot_run.py", ec)) return fs::weakly_canonical(c, ec);
  return std::nullopt;
}

std::optional<std::string> plotting_unavailable() {
  static std::once_flag once;
  static std::optional<std::string> reason;
  std::call_once(once, [] {
    if (access(kPython, X_OK) != 0) {
      reason = std::string(kPython) + " is missing (install python3-matplotlib)";
      return;
    }
    if (spawn_and_wait({kPython, "-c", "import matplotlib, numpy"}, "") != 0) {
      reason = "python3 cannot import matplotlib and numpy (install python3-matplotlib)";
      return;
    }
    if (!scripts_dir())
      reason =
          "the plot scripts (plot_run.py, plot_study.py) were not found; set "
          "TDEM_SCRIPTS_DIR to the scripts/ folder of the source tree";
  });
  return reason;
}

ScriptResult run_plot_script(const std::string& script, const std::vector<std::string>& args,
                             const fs::path& log_file) {
  ScriptResult r;
  const auto dir = scripts_dir();
  if (!dir) return r;
  std::vector<std::string> argv{kPython, (*dir / script).string()};
  argv.insert(argv.end(), args.begin(), args.end());
  r.exit_code = spawn_and_wait(argv, log_file.string());
  std::ifstream in(log_file);
  std::ostringstream text;
  text << in.rdbuf();
  r.output = text.str();
  return r;
}

namespace {

FigureReport make_figures(const char* script, const fs::path& dir,
                          const std::vector<std::string>& extra) {
  FigureReport rep;
  if (const auto why = plotting_unavailable()) {
    rep.message = "warning: no figures: " + *why;
    return rep;
  }
  const fs::path log = dir / "plots.log";
  std::vector<std::string> args{dir.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const ScriptResult r = run_plot_script(script, args, log);
  std::string written;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);)
    if (const auto k = line.find("wrote "); k != std::string::npos)
      written += (written.empty() ? "" : ", ") + fs::path(line.substr(k + 6)).filename().string();
  if (r.exit_code == 0) {
    rep.made = true;
    rep.message = fmt::format("figures: {} ({})", (dir / "figures").string(),
                              written.empty() ? "none" : written);
  } else {
    rep.message =
        fmt::format("warning: {} exited with status {}; see {}", script, r.exit_code, log.string());
  }
  return rep;
}

}  // namespace

std::vector<int> temperature_map_snapshots(const io::RunSummary& s) {
  const io::StageSummary* impact = nullptr;
  const io::StageSummary* relax = nullptr;
  for (const io::StageSummary& st : s.stages) {
    if (st.result.kind == StageKind::impact) impact = &st;
    if (st.result.kind == StageKind::relax) relax = &st;
  }
  if (!relax) return {};
  std::vector<int> picked;
  const auto& snaps = s.snapshots;
  if (impact)
    for (std::size_t k = 0; k < snaps.size(); ++k)
      if (snaps[k].time <= impact->result.end_time) picked.assign(1, static_cast<int>(k));
  const double t0 = relax->result.start_time;
  const double duration = relax->result.end_time - t0;
  for (const double f : {1e-3, 1e-2, 1e-1}) {
    int best = -1;
    double best_gap = 0.0;
    for (std::size_t k = 0; k < snaps.size(); ++k) {
      const double t = snaps[k].time - t0;
      if (!(t > 0.0) || snaps[k].time > relax->result.end_time) continue;
      const double gap = std::abs(std::log(t / (f * duration)));
      if (best < 0 || gap < best_gap) {
        best = static_cast<int>(k);
        best_gap = gap;
      }
    }
    if (best >= 0 && std::find(picked.begin(), picked.end(), best) == picked.end())
      picked.push_back(best);
  }
  return picked.size() >= 2 ? picked : std::vector<int>{};
}

FigureReport make_run_figures(const fs::path& run_dir, const std::vector<int>& snapshots) {
  std::vector<std::string> extra;
  if (!snapshots.empty()) {
    std::string list;
    for (int k : snapshots) {
      if (!list.empty()) list.push_back(',');
      list.append(std::to_string(k));
    }
    extra = {"--snapshots", list};
  }
  return make_figures("plot_run.py", run_dir, extra);
}

FigureReport make_study_figures(const fs::path& study_dir) {
  return make_figures("plot_study.py", study_dir, {});
}

}  // namespace tdem::study
