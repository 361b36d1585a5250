#pragma once
// PNG figures of runs and studies, made by the plot scripts (scripts/plot_run.py,
// scripts/plot_study.py; docs/OUTPUTS_PLOTS.md) with Debian's /usr/bin/python3 and
// matplotlib. The scripts run as child processes (posix_spawn, safe from several threads);
// their output goes to a log file. Missing python3 or matplotlib is not an error: the
// caller prints the warning and goes on.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tdem/io/run_summary.hpp"

namespace tdem::study {

/// The interpreter the figures are made with.
inline constexpr const char* kPython = "/usr/bin/python3";

/// The folder that holds plot_run.py and plot_study.py: $TDEM_SCRIPTS_DIR when set, else
/// the first of EXE_DIR/../../scripts (the build tree), EXE_DIR/../share/thermodem/scripts,
/// EXE_DIR/../scripts and ./scripts that holds plot_run.py. nullopt: none found.
std::optional<std::filesystem::path> scripts_dir();

/// Why figures cannot be made (python3, matplotlib or numpy missing, or no scripts), or
/// nullopt when they can. Checked once per process (the answer is cached).
std::optional<std::string> plotting_unavailable();

struct ScriptResult {
  int exit_code = -1;  ///< the script's exit status (-1: it did not start or was killed)
  std::string output;  ///< what it printed (stdout and stderr)
};

/// Runs `/usr/bin/python3 SCRIPTS/script args...`, stdout and stderr into log_file (its
/// text is also returned).
ScriptResult run_plot_script(const std::string& script, const std::vector<std::string>& args,
                             const std::filesystem::path& log_file);

/// What making the figures of a folder did, as one line to print.
struct FigureReport {
  bool made = false;    ///< the script ran and succeeded
  std::string message;  ///< "figures: DIR/figures (...)" or a warning
};

/// The snapshots the temperature map shows: the end of the last impact stage, then the
/// relax snapshots nearest (in log time) to 1/1000, 1/100 and 1/10 of the last relax
/// stage's duration, when the run has them; empty: let the script choose.
std::vector<int> temperature_map_snapshots(const io::RunSummary& summary);

/// scripts/plot_run.py RUN_DIR [--snapshots ...] (figures into RUN_DIR/figures, its output
/// in RUN_DIR/plots.log).
FigureReport make_run_figures(const std::filesystem::path& run_dir,
                              const std::vector<int>& snapshots = {});

/// scripts/plot_study.py STUDY_DIR (STUDY_DIR/figures, output in STUDY_DIR/plots.log).
FigureReport make_study_figures(const std::filesystem::path& study_dir);

}  // namespace tdem::study
