#pragma once
// Runs the stages of a scenario in order (docs/MODEL.md §5) and tells an observer what happens,
// so that the tool can write outputs and progress without the stages knowing about files.
#include <cstdint>
#include <string>
#include <vector>

#include "tdem/sim/health_check.hpp"
#include "tdem/sim/simulation.hpp"
#include "tdem/sim/stage_config.hpp"

namespace tdem {

/// What one stage did.
struct StageResult {
  std::string name;
  StageKind kind = StageKind::run;
  double start_time = 0.0, end_time = 0.0;  ///< simulated [s]
  long steps = 0;                           ///< mechanical steps, or relaxation solver steps
  long solver_iterations = 0;               ///< relax: conjugate-gradient iterations
  std::string end_reason;                   ///< why it ended ("quiet", "duration", "time cap", ...)
  double friction_heat = 0.0;               ///< frictional heat generated in the stage [J]
  double damping_heat = 0.0;                ///< damping heat generated in the stage [J]
  double plastic_heat = 0.0;                ///< heat of plastic work generated in the stage [J]
  double hammer_peak_force = 0.0;           ///< impact: largest hammer force [N]
  double closure_error = 0.0;               ///< ledger closure error at the end of the stage [J]
  int reequilibrations = 0;                 ///< relax: mechanical re-equilibrations run

  template <class Archive>
  void persist(Archive& ar) {
    ar(name, kind, start_time, end_time, steps, solver_iterations, end_reason, friction_heat,
       damping_heat, plastic_heat, hammer_peak_force, closure_error, reequilibrations);
  }
};

/// Where a stage stands: everything run_stage keeps besides the Simulation, so that a
/// checkpoint taken between two steps (coupled stages) or two samples (relax) continues it
/// bit for bit. A default-constructed progress starts the stage.
struct StageProgress {
  int stage = 0;            ///< index in the plan
  bool begun = false;       ///< the stage's set-up has run (a resumed stage skips it)
  StageResult result;       ///< so far
  EnergyLedger before;      ///< the ledger when the stage began
  double start = 0.0;       ///< simulated time when the stage began [s]
  double next_check = 0.0;  ///< coupled: simulated time of the next end-condition check [s]
  double threshold = 0.0;   ///< fill, impact: the quiet threshold [J per particle]
  bool grown = false, was_moving = false;  ///< fill
  bool turned = false;                     ///< impact: the hammer has turned
  std::uint64_t hammer = 0;                ///< impact: wall index of the hammer
  // relax
  std::vector<double> times;  ///< the stage's sample times [s]
  std::uint64_t sample = 0;   ///< index of the next sample time
  double offset = 0.0, t_prev = 0.0, overlap0 = 0.0;
  std::vector<double> temperature, radii_at_graph;
  std::string solver_state;  ///< the relaxation solver's archive at the checkpoint
  std::string health_state;  ///< the stage's health monitor (HealthMonitor::persist)

  template <class Archive>
  void persist(Archive& ar) {
    ar(stage, begun, result, before, start, next_check, threshold, grown, was_moving, turned,
       hammer, times, sample, offset, t_prev, overlap0, temperature, radii_at_graph, solver_state,
       health_state);
  }
};

/// Receives the run's events. Coupled stages call after_step every step (the observer
/// keeps its own schedule); the relaxation stage calls relax_sample at each probe time,
/// with particle temperatures already updated.
template <int D>
class StageObserver {
 public:
  virtual ~StageObserver() = default;
  virtual void stage_begin(const StageConfig&, const Simulation<D>&) {}
  virtual void after_step(const StageConfig&, const Simulation<D>&) {}
  virtual void relax_sample(const StageConfig&, const Simulation<D>&, double /*stage_time*/) {}
  virtual void stage_end(const StageConfig&, const Simulation<D>&, const StageResult&) {}
  /// Polled between steps; true stops the current stage and the run (e.g. on SIGINT).
  virtual bool stop_requested() { return false; }
  /// Polled at each point where the run may be checkpointed (after a coupled step, before
  /// a relax sample); true asks for a checkpoint now.
  virtual bool checkpoint_due(const Simulation<D>&) { return false; }
  /// Takes a checkpoint: the stage's progress; the rest of the state is in the simulation.
  /// Also called when a stop is requested, before the stage returns.
  virtual void checkpoint(const StageConfig&, const Simulation<D>&, const StageProgress&) {}
  /// A resumed stage continues (instead of stage_begin).
  virtual void stage_resume(const StageConfig&, const Simulation<D>&) {}
  /// The health check's limits (docs/RELIABILITY.md); nullptr: no checks.
  virtual const HealthLimits* health_limits() const { return nullptr; }
  /// The health check found trouble: called before the stage throws NumericalError with
  /// the diagnosis' message (a checkpoint of the state at the trouble, the log).
  virtual void trouble(const StageConfig&, const Simulation<D>&, const StageProgress&,
                       const HealthDiagnosis&) {}
};

/// Mean kinetic energy per free particle, translational + rotational [J].
template <int D>
double kinetic_energy_per_particle(const Simulation<D>& sim);

/// The quiet threshold of a stage [J per particle].
template <int D>
double quiet_threshold(const StageConfig& stage, const Simulation<D>& sim);

/// A measuring box: the given corners (min x, y, (z), max x, y, (z)) or, when unset, the
/// bounding box of the particles' surfaces.
template <int D>
struct MeasureBox {
  Vec<D> lo{}, hi{};       ///< corners [m]
  double volume() const {  ///< [m^3] (2D: area [m^2])
    double v = 1.0;
    for (int d = 0; d < D; ++d) v *= hi[d] > lo[d] ? hi[d] - lo[d] : 0.0;
    return v;
  }
  bool contains(const Vec<D>& x) const {
    for (int d = 0; d < D; ++d)
      if (x[d] < lo[d] || x[d] > hi[d]) return false;
    return true;
  }
};
template <int D>
MeasureBox<D> measure_box(const Simulation<D>& sim,
                          const std::optional<std::array<double, 6>>& box);

/// Solid fraction of the particles whose centres lie in the measuring box [-].
template <int D>
double solid_fraction(const Simulation<D>& sim, const std::optional<std::array<double, 6>>& box);

/// Runs one stage. Returns false if the observer asked to stop.
template <int D>
bool run_stage(const StageConfig& stage, Simulation<D>& sim, StageObserver<D>& observer,
               StageResult& result);
/// The same, from `progress` (fresh: from the start; begun: a stage resumed from a
/// checkpoint, whose simulation and observer state have been restored).
template <int D>
bool run_stage(const StageConfig& stage, Simulation<D>& sim, StageObserver<D>& observer,
               StageResult& result, StageProgress& progress);

/// Runs all stages in order; stops early when the observer asks to.
template <int D>
std::vector<StageResult> run_stages(const std::vector<StageConfig>& stages, Simulation<D>& sim,
                                    StageObserver<D>& observer);

}  // namespace tdem
