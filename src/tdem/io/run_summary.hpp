#pragma once
// summary.json: what a run did, in one machine-readable file.
#include <string>
#include <vector>

#include "tdem/sim/energy_ledger.hpp"
#include "tdem/sim/log_fit.hpp"
#include "tdem/sim/stage_runner.hpp"

namespace tdem::io {

struct WallSummary {
  std::string name;
  double heat = 0.0;  ///< heat taken up by the wall [J]
  double work = 0.0;  ///< work done on the particles (prescribed motion) [J]
  int contacts = 0;   ///< particles touching at the end
};

struct SnapshotRecord {
  std::string file;  ///< the CSV snapshot
  long step = 0;
  double time = 0.0;  ///< [s]
  std::string vtu;    ///< the VTK snapshot of the same moment (empty: none)
  template <class Archive>
  void persist(Archive& ar) {
    ar(file, step, time, vtu);
  }
};

/// One stage as it ran, with the state at its end.
struct StageSummary {
  StageResult result;
  double solid_fraction = 0.0;      ///< at the end [-]
  double coordination = 0.0;        ///< 2 particle contacts / free particles at the end [-]
  double peak_overlap_ratio = 0.0;  ///< largest max delta / R_min over the stage's steps [-]
  double wall_clock = 0.0;          ///< [s]
  /// the stepping alone [s]: wall_clock less the stage's opening samples and its closing
  /// outputs (last snapshot, statistics); what LIGGGHTS reports as "Loop time" of a run
  double loop_clock = 0.0;
  double elastic = 0.0;           ///< stored elastic energy at the end [J]
  double dissipated = 0.0;        ///< ledger "dissipated" at the end (damping, caught hammer) [J]
  double mean_temperature = 0.0;  ///< heat-capacity-weighted mean temperature at the end [K]
  double max_temperature = 0.0;   ///< largest particle temperature at the end [K]
  template <class Archive>
  void persist(Archive& ar) {
    ar(result, solid_fraction, coordination, peak_overlap_ratio, wall_clock, loop_clock, elastic,
       dissipated, mean_temperature, max_temperature);
  }
};

/// One probe and its log-law fit dT = A ln t + B (docs/MODEL.md §6).
struct ProbeSummary {
  std::string name;
  std::string kind;                   ///< "point" or "box"
  std::vector<double> position;       ///< the point or the box centre [m]
  long members = 0;                   ///< particles averaged in the fitted stage
  std::string fit_stage;              ///< the relax stage fitted; empty: the whole run
  double fit_t0 = 0.0, fit_t1 = 0.0;  ///< window, in the fitted series' time [s]
  LogFit fit;                         ///< A [K], B [K], R^2, points
  double t_half = 0.0;                ///< time to half the final rise [s] (NaN: no rise)
  double initial_temperature = 0.0;   ///< at the start of the fitted series [K]
  double final_rise = 0.0;            ///< rise at its end [K]
};

/// Particle temperatures [K].
struct TemperatureSummary {
  double peak = 0.0;                        ///< highest particle temperature seen at any sample
  double peak_time = 0.0;                   ///< when [s]
  double mean = 0.0, min = 0.0, max = 0.0;  ///< at the end
};

/// The effective conductivity of the final contact network along the vertical axis (y in
/// 2D, z in 3D), from a steady flux run between its bottom and top slabs
/// (tdem::effective_conductivity), and the diffusivity it implies.
struct ConductivitySummary {
  bool measured = false;
  std::string note;                    ///< why not measured, when not
  int axis = 1;                        ///< 0 x, 1 y, 2 z
  double conductivity = 0.0;           ///< k_e: 3D [W/(m K)], 2D per unit depth [W/K]
  double heat_capacity_density = 0.0;  ///< sum m c / volume (2D: area) of the measuring box
  double diffusivity = 0.0;            ///< D_e = k_e / (heat capacity density) [m^2/s]
  double length = 0.0;                 ///< between the two slabs [m]
  double cross_section = 0.0;          ///< 3D [m^2], 2D [m]
};

struct RunSummary {
  std::string status = "completed";  ///< "completed", "numerical_error" or "interrupted"
  std::string message;               ///< why it stopped early (empty when completed)
  std::string scenario;              ///< scenario file ("<default>" for the embedded one)
  int dimension = 3;
  long particles = 0;
  long steps = 0;
  double time = 0.0;                ///< simulated [s]
  double duration = 0.0;            ///< requested [s] (NaN with [[stage]] blocks)
  double dt = 0.0;                  ///< [s]
  std::string dt_limited_by;        ///< "explicit", "rayleigh" or "hertz"
  double rayleigh_time = 0.0;       ///< [s]
  double hertz_time = 0.0;          ///< at impact_speed [s]
  double impact_speed = 0.0;        ///< [m/s]
  double thermal_step_limit = 0.0;  ///< explicit limit at the end [s] (inf: no conduction)
  long thermal_substeps = 0;
  long particle_contacts = 0;
  long wall_contacts = 0;
  double max_overlap_ratio = 0.0;  ///< [-]
  long neighbor_builds = 0;
  EnergyLedger ledger;          ///< at the end [J]
  double initial_energy = 0.0;  ///< ledger total at setup [J]
  double closure_error = 0.0;   ///< [J]
  double energy_scale = 0.0;    ///< what the relative error is measured against [J]
  std::vector<WallSummary> walls;
  std::vector<StageSummary> stages;
  double solid_fraction = 0.0;  ///< at the end [-]
  double coordination = 0.0;    ///< mean coordination number at the end [-]
  double heat_capacity = 0.0;   ///< sum of the particles' m c [J/K]
  double mass = 0.0;            ///< sum of the particles' masses [kg]
  ConductivitySummary conductivity;
  TemperatureSummary temperature;
  std::vector<ProbeSummary> probes;
  std::vector<SnapshotRecord> snapshots;
  double wall_clock = 0.0;  ///< [s]

  double relative_closure_error() const {
    return energy_scale > 0.0 ? closure_error / energy_scale : 0.0;
  }
};

/// Sum of the magnitudes of a ledger's accounts (not the by-cause heat fields) [J].
double ledger_magnitude(const EnergyLedger& e);

/// The summary as pretty-printed JSON text (non-finite numbers become null).
std::string summary_json(const RunSummary& s);

}  // namespace tdem::io
