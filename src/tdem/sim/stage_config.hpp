#pragma once
// Stages of a run (docs/MODEL.md §5): fill -> impact -> relax, each with its end condition.
#include <array>
#include <optional>
#include <string>

#include "tdem/core/vec.hpp"

namespace tdem {

enum class StageKind {
  fill,    ///< settle under gravity (or grow radii to a target solid fraction), until quiet
  impact,  ///< a hammer (free rigid wall) strikes the bed; until it stopped/rebounded and quiet
  relax,   ///< frozen contact network, heat only, for a given physical time
  run      ///< plain coupled thermo-mechanics for a given time
};

/// The name of a stage kind as scenarios and outputs spell it.
inline const char* stage_kind_name(StageKind kind) {
  switch (kind) {
    case StageKind::fill:
      return "fill";
    case StageKind::impact:
      return "impact";
    case StageKind::relax:
      return "relax";
    case StageKind::run:
      return "run";
  }
  return "run";
}

enum class FillMode { settle, grow };
enum class RelaxSolver { implicit, explicit_euler };

struct StageConfig {
  StageKind kind = StageKind::run;
  std::string name;       ///< label in logs and outputs
  double duration = 0.0;  ///< run/relax: physical time [s]; fill/impact: cap [s] (0 = none)
  // quiet criterion (fill, impact): mean kinetic energy per particle below this [J]; unset:
  // 1/2 m_mean quiet_speed^2
  std::optional<double> kinetic_energy_per_particle;
  double quiet_speed = 1e-3;     ///< [m/s]
  double check_interval = 1e-4;  ///< how often the end condition is checked [s]
  // fill
  FillMode fill_mode = FillMode::settle;
  double target_solid_fraction = 0.0;  ///< grow: radii grow until this fraction [-]
  double growth_rate = 10.0;           ///< grow: relative radius growth per second [1/s]
  std::optional<std::array<double, 6>> measure_box;  ///< solid-fraction box (min, max) [m]
  // impact
  std::string hammer;         ///< name of the wall that becomes the hammer
  double hammer_mass = 0.0;   ///< M [kg]
  double hammer_speed = 0.0;  ///< v0 towards the bed [m/s]
  double hammer_gap = 0.0;    ///< gap left between hammer and bed at the start [m]
  /// catch the hammer when it turns (its speed towards the bed reaches zero) and hold it
  /// there for the rest of the run, as an HVC press holds the punch after the blow
  bool hold_hammer = false;
  // relax
  RelaxSolver solver = RelaxSolver::implicit;
  double first_step = 0.0;           ///< implicit: first step [s] (0 = automatic)
  double step_growth = 1.1;          ///< implicit: step growth factor per step [-]
  double max_step = 0.0;             ///< implicit: cap on the step [s] (0 = duration / 20)
  double samples_per_decade = 10.0;  ///< probe samples on a log time grid [-]
  double first_sample = 0.0;  ///< first probe time after the stage starts [s] (0 = automatic)
  /// re-equilibrate mechanically when thermal expansion changed an overlap by more than
  /// this fraction of the mean overlap (0 = never)
  double reequilibrate_threshold = 0.0;
  long reequilibrate_steps = 2000;  ///< mechanical steps of one re-equilibration [-]
  int line = 0;                     ///< scenario line (for messages)
};

}  // namespace tdem
