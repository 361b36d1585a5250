#pragma once
// Run-wide switches and constants of a simulation.
#include "tdem/contact/contact_law.hpp"
#include "tdem/core/vec.hpp"

namespace tdem {

/// Mass model of 2D disks (docs/MODEL.md §2).
enum class MassModel2D {
  sphere,   ///< a monolayer of spheres: m = 4/3 pi R^3 rho, I = 2/5 m R^2
  cylinder  ///< disks of thickness t: m = pi R^2 t rho, I = m R^2 / 2
};

template <int D>
struct SimParams {
  double dt = 1e-7;   ///< mechanical time step [s]
  Vec<D> gravity{};   ///< [m/s^2]
  double skin = 0.0;  ///< neighbour skin [m]; 0 = automatic (0.25 R_mean)
  MassModel2D mass_model = MassModel2D::sphere;
  double thickness = 0.0;  ///< disk thickness for MassModel2D::cylinder [m]
  ContactOptions contact;
  bool frictional_heat = true;  ///< slip (and rolling) dissipation becomes heat
  bool damping_heat = false;    ///< viscous damping dissipation becomes heat
  /// share of the contact laws' plastic work that becomes heat [-]; the rest is cold work
  double plastic_heat_fraction = 1.0;
  bool thermal = true;  ///< integrate temperatures
  bool thermal_expansion = false;
  double reference_temperature = 300.0;  ///< T_ref of the reference radii [K]
  int thermal_interval = 1;              ///< temperatures are updated every N mechanical steps
  /// when the thermal step exceeds the explicit limit, split it into stable sub-steps on
  /// the current contact network (otherwise the update is refused: NumericalError)
  bool thermal_substep = false;
  double thermal_safety = 0.9;  ///< sub-steps are at most this fraction of the limit [-]
  /// OpenMP threads of the step. 0 = automatic: omp_get_max_threads() (OMP_NUM_THREADS),
  /// but one thread for small systems. 1 = the serial reference path. Results of different
  /// thread counts agree to round-off; a given count is reproducible run to run.
  int threads = 0;
  /// Contacts through the scalar loop over evaluate_lane even without rolling resistance:
  /// the reference the vectorised pair kernel is tested against (slower; tests only).
  bool reference_pair_kernel = false;

  /// The routing table: the share of each cause of dissipation that becomes heat.
  HeatRouting heat_routing() const {
    return {frictional_heat ? 1.0 : 0.0, damping_heat ? 1.0 : 0.0, plastic_heat_fraction};
  }
};

}  // namespace tdem
