#pragma once
// summary.json: what a run did, in one machine-readable file.
#include <string>
#include <vector>

#include "tdem/sim/energy_ledger.hpp"

namespace tdem::io {

struct WallSummary {
  std::string name;
  double heat = 0.0;  ///< heat taken up by the wall [J]
  double work = 0.0;  ///< work done on the particles (prescribed motion) [J]
  int contacts = 0;   ///< particles touching at the end
};

struct SnapshotRecord {
  std::string file;
  long step = 0;
  double time = 0.0;  ///< [s]
};

struct RunSummary {
  std::string status = "completed";  ///< "completed", "numerical_error" or "interrupted"
  std::string message;               ///< why it stopped early (empty when completed)
  std::string scenario;              ///< scenario file ("<default>" for the embedded one)
  int dimension = 3;
  long particles = 0;
  long steps = 0;
  double time = 0.0;                ///< simulated [s]
  double duration = 0.0;            ///< requested [s]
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
