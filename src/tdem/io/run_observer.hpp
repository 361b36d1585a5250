#pragma once
// The observer `tdem run` hands to run_stages: it writes snapshots, energy.csv and
// probes.csv on their schedules, prints stage lines and progress, records each stage for
// summary.json and passes a stop request (SIGINT/SIGTERM) on to the stages.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "tdem/core/archive.hpp"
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
  bool vtk = false;  ///< VTK snapshots (.vtu, particles.pvd, walls.pvd) too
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
  /// checkpoints (docs/RELIABILITY.md): every this many seconds of wall clock (0 = none),
  /// every this many coupled steps and relax samples (0 = none); and when stopped
  double checkpoint_interval = 0.0;
  long checkpoint_steps = 0;
  long checkpoint_samples = 0;
  bool checkpoints = false;     ///< write checkpoints at all (also on a stop)
  std::string checkpoint_meta;  ///< archived run identity, the first record of each checkpoint
  /// the health check (docs/RELIABILITY.md); unset: none
  std::optional<HealthLimits> health;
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
  bool checkpoint_due(const Simulation<D>& sim) override;
  /// Writes DIR/checkpoint.bin (atomically): the identity, the stage progress, the
  /// simulation and this observer's state with the log, summary and probe series.
  void checkpoint(const StageConfig& stage, const Simulation<D>& sim,
                  const StageProgress& progress) override;
  void stage_resume(const StageConfig& stage, const Simulation<D>& sim) override;
  const HealthLimits* health_limits() const override {
    return m_schedule.health ? &*m_schedule.health : nullptr;
  }
  /// Logs the diagnosis (stderr too) and writes DIR/checkpoint.trouble.bin, the state at
  /// the trouble (checkpoint.bin, the last good state, is kept).
  void trouble(const StageConfig& stage, const Simulation<D>& sim, const StageProgress& progress,
               const HealthDiagnosis& diagnosis) override;
  /// Checkpoints written by this process, and the step of the last one (-1: none).
  long checkpoints_written() const { return m_checkpoints; }
  long last_checkpoint_step() const { return m_checkpoint_step; }

  /// This observer's state with its log, summary and probe series (checkpoints). After a
  /// read the next call is stage_resume.
  template <class Archive>
  void persist(Archive& ar) {
    double elapsed_now = elapsed();
    ar(elapsed_now);
    if constexpr (std::is_same_v<Archive, ArchiveReader>)
      m_elapsed_offset = elapsed_now - m_progress.elapsed();
    ar(m_log, m_summary.stages, m_summary.snapshots, m_summary.energy_scale, m_probes, m_energy,
       m_vtk, m_stage_index, m_stage_start, m_stage_wall, m_loop_wall, m_ledger_at_begin,
       m_stage_steps, m_peak_overlap, m_energy_every, m_next_energy, m_probe_every, m_next_probe,
       m_relax_samples, m_relax_grid, m_next_relax_snapshot, m_last_relax, m_last_relax_duration,
       m_next_snapshot, m_energy_step, m_snapshot_step, m_energy_time, m_snapshot_time,
       m_peak_temperature, m_peak_time);
  }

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
  /// Wall clock of the run so far, earlier sessions of a resumed run included [s].
  double elapsed() const { return m_elapsed_offset + m_progress.elapsed(); }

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
  void write_checkpoint(const std::string& name, const Simulation<D>& sim,
                        const StageProgress& progress);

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
  double m_loop_wall = 0.0;  // elapsed() when the stage's stepping began (its samples taken) [s]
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
  // checkpoints
  double m_elapsed_offset = 0.0;   // wall clock of earlier sessions [s]
  double m_checkpoint_wall = 0.0;  // elapsed() at the last checkpoint (or the start) [s]
  long m_checkpoint_step = -1;     // step of the last checkpoint
  long m_points_since = 0;         // steps or samples since the last checkpoint
  long m_checkpoints = 0;
};

}  // namespace tdem::io
