// `tdem run [SCENARIO.toml] --out DIR [--force] [--no-plots]`: load and validate a scenario,
// run it into its run folder (study::run_scenario) and make its figures
// (scripts/plot_run.py) (docs/INPUT.md).
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "stop_signal.hpp"
#include "tdem/core/error.hpp"
#include "tdem/io/run_directory.hpp"
#include "tdem/scenario/default_scenario.hpp"
#include "tdem/scenario/scenario_loader.hpp"
#include "tdem/study/plots.hpp"
#include "tdem/study/scenario_run.hpp"

namespace tdem::app {

namespace {

struct RunOptions {
  std::string scenario;  // empty: the embedded default
  std::string out;
  bool force = false;
  bool no_plots = false;
  int threads = 0;  // engine threads; 0 = OMP_NUM_THREADS (one below 4,096 particles)
};

int run(const RunOptions& opt) {
  io::RunDirectory::check(opt.out, opt.force);
  scenario::Scenario sc;
  study::RunOptions run;
  run.out = opt.out;
  run.force = opt.force;
  run.threads = opt.threads;
  if (opt.scenario.empty()) {
    run.label = std::string(scenario::kDefaultScenarioName);
    sc = scenario::load_scenario_text(scenario::default_scenario_toml(), run.label, ".");
  } else {
    run.label = opt.scenario;
    sc = scenario::load_scenario_file(opt.scenario);
  }
  StopSignalGuard guard;
  run.stop = [] { return g_stop_signal != 0; };
  run.stop_reason = [] { return fmt::format("signal {}", static_cast<int>(g_stop_signal)); };
  const study::RunResult result = study::run_scenario(sc, run);
  if (!opt.no_plots && result.exit_code == kExitOk) {
    const study::FigureReport fig =
        study::make_run_figures(result.dir, study::temperature_map_snapshots(result.summary));
    std::cout << fig.message << "\n";
  }
  return result.exit_code;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand(
      "run", "Run a scenario (the embedded default when no file is given) into a run folder");
  sub->add_option("scenario", opt->scenario, "scenario file (TOML, see docs/INPUT.md)");
  sub->add_option("--out", opt->out, "run folder to create for the outputs")->required();
  sub->add_flag("--force", opt->force,
                "reuse an existing folder, replacing the outputs of an earlier run");
  sub->add_flag("--no-plots", opt->no_plots, "do not make the PNG figures (scripts/plot_run.py)");
  sub->add_option("--threads", opt->threads,
                  "engine threads (default: OMP_NUM_THREADS; one below 4,096 particles)")
      ->check(CLI::Range(0, 1024));
  sub->callback([opt, &exit_code] { exit_code = run(*opt); });
}

}  // namespace tdem::app
