#pragma once
// The observer `tdem run` hands to run_stages: it writes snapshots, energy.csv and
// probes.csv on their schedules, prints stage lines and progress, records each stage for
// summary.json and passes a stop request (SIGINT/SIGTERM) on to the stages.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tdem/io/energy_csv.hpp"
#include "tdem/io/probe_recorder.hpp"
#include "tdem/io/run_directory.hpp"
#include "tdem/io/run_log.hpp"
#include "tdem/io/run_summary.hpp"
#include "tdem/io/vtk_writer.hpp"
#include "tdem/sim/stage_runner.hpp"

namespace tdem::io {

/// When the observer writes what (docs/INPUT.md, [output]).
struct RunSchedule {
  /// coupled stages [s of simulated time]; 0 = only at the start and at each stage end
  double snapshot_interval = 0.0;
  bool vtk = false;                ///< VTK snapshots (.vtu, particles.pvd, walls.pvd) too
  /// relax stages: snapshots at stage times 10^(k / n), n per decade (0 = at the end only)
  double relax_snapshots_per_decade = 0.0;
  double energy_interval = 0.0;    ///< coupled stages [s]; 0 = automatic per stage
  double probe_interval = 0.0;     ///< coupled stages [s]; 0 = automatic per stage
  double progress_interval = 2.0;  ///< [s wall clock]; 0 = no progress reports
  bool terminal = false;           ///< progress as one updating line (stderr is a terminal)
  int stage_count = 1;             ///< for "stage 2/3" labels
  /// box the solid fraction is measured in (min, max) [m]; unset: the particles' extent
  std::optional<std::array<double, 6>> measure_box;
  std::function<bool()> stop;  ///< polled between steps; true ends the run
};

/// Mean coordination number 2 (particle contacts) / (free particles) of the last force
/// evaluation [-].
template <int D>
double coordination_number(const Simulation<D>& sim);

template <int D>
class RunObserver final : public StageObserver<D> {
 public:
  RunObserver(const RunDirectory& dir, RunLog& log, RunSummary& summary, ProbeRecorder& probes,
              RunSchedule schedule);

  /// Before the first stage: the first energy row and snapshot.
  void start(const Simulation<D>& sim);
  void stage_begin(const StageConfig& stage, const Simulation<D>& sim) override;
  void after_step(const StageConfig& stage, const Simulation<D>& sim) override;
  void relax_sample(const StageConfig& stage, const Simulation<D>& sim, double stage_time) override;
  void stage_end(const StageConfig& stage, const Simulation<D>& sim,
                 const StageResult& result) override;
  bool stop_requested() override { return m_schedule.stop && m_schedule.stop(); }

  /// Records the stage that an exception cut short (end_reason = reason).
  void abort_stage(const Simulation<D>& sim, const std::string& reason);
  /// After the stages, also after an error: the last energy row and snapshot, energy.csv
  /// and probes.csv written, the progress line cleared.
  void finish(const Simulation<D>& sim);

  /// Prints and logs a line (clearing the progress line first).
  void say(const std::string& line, bool to_stderr = false);

  const EnergyCsv& energy() const { return m_energy; }
  /// Highest particle temperature seen at any sample [K] and when [s].
  double peak_temperature() const { return m_peak_temperature; }
  double peak_time() const { return m_peak_time; }
  /// Recorder index of the last relax stage begun (-1: none) and that stage's duration [s].
  int last_relax_stage() const { return m_last_relax; }
  double last_relax_duration() const { return m_last_relax_duration; }
  double elapsed() const { return m_progress.elapsed(); }

 private:
  void sample_energy(const Simulation<D>& sim, bool check);
  void sample_probes(const Simulation<D>& sim, double stage_time);
  void maybe_snapshot(const Simulation<D>& sim);
  void write_snapshot(const Simulation<D>& sim);
  void track_temperature(const Simulation<D>& sim);
  /// Mean and largest particle temperature now [K].
  void temperature_stats(const Simulation<D>& sim, StageSummary& st);
  void report(const StageConfig& stage, const Simulation<D>& sim, double done);
  void write_tables() const;

  const RunDirectory& m_dir;
  RunLog& m_log;
  RunSummary& m_summary;
  ProbeRecorder& m_probes;
  RunSchedule m_schedule;
  EnergyCsv m_energy;
  ProgressMeter m_progress;
  std::optional<VtkSeriesWriter> m_vtk;
  std::vector<double> m_scratch;
  // the stage under way
  const StageConfig* m_stage = nullptr;
  int m_stage_index = -1;
  double m_stage_start = 0.0, m_stage_wall = 0.0;
  EnergyLedger m_ledger_at_begin;
  long m_stage_steps = 0;
  double m_peak_overlap = 0.0;
  double m_energy_every = 0.0, m_next_energy = 0.0;
  double m_probe_every = 0.0, m_next_probe = 0.0;
  long m_relax_samples = 0, m_relax_grid = 0;
  double m_next_relax_snapshot = 0.0;  // stage time of the next relax snapshot [s]
  int m_last_relax = -1;
  double m_last_relax_duration = 0.0;
  // schedules and de-duplication
  double m_next_snapshot = 0.0;
  long m_energy_step = -1, m_snapshot_step = -1;
  double m_energy_time = -1.0, m_snapshot_time = -1.0;
  double m_peak_temperature = 0.0, m_peak_time = 0.0;
};

}  // namespace tdem::io
