#pragma once
// One scenario run into its run folder: what `tdem run` does, and what `tdem study` does for
// each system (docs/INPUT.md, docs/HVC_STUDY.md). It chooses the time step, builds the
// Simulation, runs the stages with an io::RunObserver (applying each fill stage's contact
// override while it runs), fits the probes and writes summary.json, run.log and the rest.
// A run touches nothing but its own Simulation, folder and log, so several may run at once
// on different threads.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "tdem/io/run_summary.hpp"
#include "tdem/scenario/scenario.hpp"

namespace tdem::study {

struct RunOptions {
  std::string out;     ///< run folder
  bool force = false;  ///< reuse a non-empty folder, replacing an earlier run's outputs
  std::string label;   ///< the scenario's name in messages and summary.json
  std::string prefix;  ///< put before every line on the screen ("[A] "); not in run.log
  bool quiet = false;  ///< print nothing on the screen (run.log is still written)
  /// progress as plain periodic lines even on a terminal (when runs share the terminal)
  bool plain_progress = false;
  int threads = 0;             ///< engine threads (SimParams::threads; 0 = automatic)
  std::function<bool()> stop;  ///< polled between steps; true ends the run (status interrupted)
  /// a short name of the cause stop() reports, for the summary message ("signal 2")
  std::function<std::string()> stop_reason;
  /// write DIR/checkpoint.bin on the scenario's schedule and on a stop (tdem run)
  bool checkpoints = false;
  double checkpoint_interval = -1.0;  ///< [s wall clock]; < 0: the scenario's
  /// recorded in each checkpoint: the scenario file (absolute; empty: the embedded
  /// default) and the FNV-1a hash of its text, checked by --resume
  std::string scenario_path;
  std::uint64_t scenario_hash = 0;
  /// a checkpoint's payload (io::read_checkpoint_file) to continue; empty: a new run
  std::string resume;
};

/// Who wrote a checkpoint: the first record of its payload.
struct CheckpointIdentity {
  std::string version;        ///< tdem version
  std::string scenario_path;  ///< absolute; empty: the embedded default scenario
  std::uint64_t scenario_hash = 0;
  std::string label;  ///< the scenario's name in messages
  int threads = 1;    ///< engine threads of the run (bitwise continuation needs the same)
  template <class Archive>
  void persist(Archive& ar) {
    ar(version, scenario_path, scenario_hash, label, threads);
  }
};

/// The identity at the head of a checkpoint payload; throws InputError when damaged.
CheckpointIdentity checkpoint_identity(const std::string& payload, const std::string& file);

struct RunResult {
  int exit_code = 0;  ///< kExitOk, kExitNumerical or kExitInterrupted
  io::RunSummary summary;
  std::filesystem::path dir;
  double wall_clock = 0.0;  ///< [s], the whole run including set-up and output
};

/// Runs the scenario. Throws InputError before the folder is created when the folder
/// cannot be used or the thermal step is unstable; numerical trouble and interruption end
/// the run with its outputs written and the exit code set.
RunResult run_scenario(const scenario::Scenario& sc, const RunOptions& opt);

/// What run_scenario checks before it creates the folder (the thermal step against the
/// explicit limit of the initial contacts), without running: throws InputError.
void check_scenario(const scenario::Scenario& sc);

/// A rough relative cost of a run, particles / dt [1/s], to start the costliest first.
double estimated_cost(const scenario::Scenario& sc);

}  // namespace tdem::study
