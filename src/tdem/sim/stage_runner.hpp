#pragma once
// Runs the stages of a scenario in order (MODEL.md §5) and tells an observer what happens,
// so that the tool can write outputs and progress without the stages knowing about files.
#include <string>
#include <vector>

#include "tdem/sim/simulation.hpp"
#include "tdem/sim/stage_config.hpp"

namespace tdem {

/// What one stage did.
struct StageResult {
  std::string name;
  StageKind kind = StageKind::run;
  double start_time = 0.0, end_time = 0.0;  ///< simulated [s]
  long steps = 0;             ///< mechanical steps, or relaxation solver steps
  long solver_iterations = 0; ///< relax: conjugate-gradient iterations
  std::string end_reason;     ///< why it ended ("quiet", "duration", "time cap", ...)
  double friction_heat = 0.0; ///< frictional heat generated in the stage [J]
  double damping_heat = 0.0;  ///< damping heat generated in the stage [J]
  double hammer_peak_force = 0.0;  ///< impact: largest hammer force [N]
  double closure_error = 0.0; ///< ledger closure error at the end of the stage [J]
  int reequilibrations = 0;   ///< relax: mechanical re-equilibrations run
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
  Vec<D> lo{}, hi{};  ///< corners [m]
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

/// Runs all stages in order; stops early when the observer asks to.
template <int D>
std::vector<StageResult> run_stages(const std::vector<StageConfig>& stages, Simulation<D>& sim,
                                    StageObserver<D>& observer);

}  // namespace tdem
