// `tdem study [STUDY.toml] --out DIR [--force] [--no-plots] [--jobs N]`: load and validate a
// study (the embedded default study of the paper's three systems when no file is given),
// run its systems and compare them (docs/INPUT.md "Studies", docs/HVC_STUDY.md).
#include <fmt/format.h>

#include <memory>
#include <string>

#include "commands.hpp"
#include "stop_signal.hpp"
#include "tdem/io/run_directory.hpp"
#include "tdem/study/study_config.hpp"
#include "tdem/study/study_runner.hpp"

namespace tdem::app {

namespace {

struct StudyCommandOptions {
  std::string study;  // empty: the embedded default
  std::string out;
  bool force = false;
  bool no_plots = false;
  int jobs = 0;
};

int run(const StudyCommandOptions& opt) {
  io::RunDirectory::check(opt.out, opt.force);
  const study::StudyConfig cfg =
      opt.study.empty() ? study::load_study_text(study::default_study_toml(),
                                                 std::string(study::kDefaultStudyName), ".")
                        : study::load_study_file(opt.study);
  study::StudyOptions so;
  so.out = opt.out;
  so.force = opt.force;
  so.plots = !opt.no_plots;
  so.jobs = opt.jobs;
  StopSignalGuard guard;
  so.stop = [] { return g_stop_signal != 0; };
  so.stop_reason = [] { return fmt::format("signal {}", static_cast<int>(g_stop_signal)); };
  return study::run_study(cfg, so);
}

}  // namespace

void add_study_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<StudyCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "study",
      "Run a study's systems and compare them (the paper's three systems when no file is given)");
  sub->add_option("study", opt->study, "study file (TOML, see docs/INPUT.md, Studies)");
  sub->add_option("--out", opt->out, "study folder to create for the outputs")->required();
  sub->add_flag("--force", opt->force,
                "reuse an existing folder, replacing the outputs of an earlier study");
  sub->add_flag("--no-plots", opt->no_plots,
                "do not make the PNG figures (scripts/plot_run.py, plot_study.py)");
  sub->add_option("--jobs", opt->jobs,
                  "systems run at once (default: the study's parallel, "
                  "else the number of cores)")
      ->check(CLI::Range(1, 256));
  sub->callback([opt, &exit_code] { exit_code = run(*opt); });
}

}  // namespace tdem::app
