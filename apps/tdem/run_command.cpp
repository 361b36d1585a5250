// `tdem run [SCENARIO.toml] --out DIR [--force] [--no-plots]`: load and validate a scenario,
// run it into its run folder (study::run_scenario) and make its figures
// (scripts/plot_run.py) (docs/INPUT.md). `tdem run --resume DIR` continues a run from
// DIR/checkpoint.bin (docs/RELIABILITY.md).
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <string>

#include "commands.hpp"
#include "stop_signal.hpp"
#include "tdem/core/error.hpp"
#include "tdem/io/checkpoint_file.hpp"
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
  std::string resume;                 // a run folder to continue from its checkpoint
  double checkpoint_interval = -1.0;  // [s wall clock]; < 0: the scenario's
  bool force = false;
  bool no_plots = false;
  int threads = 0;  // engine threads; 0 = OMP_NUM_THREADS (one below 4,096 particles)
};

/// The text of a scenario file (for the hash a checkpoint records); empty when unreadable.
std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::uint64_t text_hash(const std::string& text) {
  return io::fnv1a64(text.data(), text.size());
}

/// --resume DIR: the checkpoint, the scenario it names (unchanged since), the thread count.
void prepare_resume(const RunOptions& opt, scenario::Scenario& sc, study::RunOptions& run) {
  if (!opt.scenario.empty() || !opt.out.empty() || opt.force)
    throw InputError(opt.resume, 0, "--resume",
                     "continues the run in that folder with its own scenario: give no "
                     "scenario file, --out or --force with it");
  const std::filesystem::path file = std::filesystem::path(opt.resume) / "checkpoint.bin";
  int dimension = 0;
  run.resume = io::read_checkpoint_file(file, dimension);
  const study::CheckpointIdentity id = study::checkpoint_identity(run.resume, file.string());
  run.out = opt.resume;
  run.label = id.label;
  run.scenario_path = id.scenario_path;
  run.scenario_hash = id.scenario_hash;
  run.threads = opt.threads > 0 ? opt.threads : id.threads;
  if (id.scenario_path.empty()) {
    sc = scenario::load_scenario_text(scenario::default_scenario_toml(), run.label, ".");
  } else {
    const std::string text = file_text(id.scenario_path);
    if (text.empty() || text_hash(text) != id.scenario_hash)
      throw InputError(id.scenario_path, 0, "--resume",
                       "the scenario file of the checkpointed run is missing or has changed "
                       "since (its hash differs); restore it, or start a new run");
    sc = scenario::load_scenario_file(id.scenario_path);
  }
  if (sc.config.dimension() != dimension)
    throw InputError(file.string(), 0, "--resume",
                     fmt::format("the checkpoint is of a {}D run, the scenario is {}D", dimension,
                                 sc.config.dimension()));
  if (opt.threads > 0 && opt.threads != id.threads)
    std::cerr << fmt::format(
        "tdem: note: the run used {} thread(s), resuming with {}: results agree to round-off, "
        "not bit for bit\n",
        id.threads, opt.threads);
}

int run(const RunOptions& opt) {
  scenario::Scenario sc;
  study::RunOptions run;
  run.force = opt.force;
  run.threads = opt.threads;
  run.checkpoints = true;
  run.checkpoint_interval = opt.checkpoint_interval;
  if (!opt.resume.empty()) {
    prepare_resume(opt, sc, run);
  } else {
    if (opt.out.empty())
      throw InputError("", 0, "--out", "a run folder is required (or --resume DIR)");
    io::RunDirectory::check(opt.out, opt.force);
    run.out = opt.out;
    if (opt.scenario.empty()) {
      run.label = std::string(scenario::kDefaultScenarioName);
      sc = scenario::load_scenario_text(scenario::default_scenario_toml(), run.label, ".");
    } else {
      run.label = opt.scenario;
      sc = scenario::load_scenario_file(opt.scenario);
      run.scenario_path = std::filesystem::absolute(opt.scenario).lexically_normal().string();
      run.scenario_hash = text_hash(file_text(opt.scenario));
    }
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
  sub->add_option("--out", opt->out, "run folder to create for the outputs");
  sub->add_option("--resume", opt->resume,
                  "continue the run in this folder from its last checkpoint (bitwise the same "
                  "results as an uninterrupted run on the same thread count)");
  sub->add_option("--checkpoint-every", opt->checkpoint_interval,
                  "seconds of wall clock between checkpoints (default: the scenario's "
                  "output.checkpoint_interval, 600; 0 = only when stopped)")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--force", opt->force,
                "reuse an existing folder, replacing the outputs of an earlier run");
  sub->add_flag("--no-plots", opt->no_plots, "do not make the PNG figures (scripts/plot_run.py)");
  sub->add_option("--threads", opt->threads,
                  "engine threads (default: OMP_NUM_THREADS; one below 4,096 particles)")
      ->check(CLI::Range(0, 1024));
  sub->callback([opt, &exit_code] { exit_code = run(*opt); });
}

}  // namespace tdem::app
