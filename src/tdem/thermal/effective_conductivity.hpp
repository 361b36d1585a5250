#pragma once
// Effective conductivity of a packing from a steady-state flux run (docs/MODEL.md §1): hold the
// two ends of the packing at T_hot and T_cold, solve the steady state on the contact
// network, measure the heat flow Q through it and return k_e = Q L / (A dT).
// 3D: A is an area and k_e is in W/(m K); 2D: A is a width and k_e is per unit depth, in
// W/K (a triangular lattice of bond conductance H has k_e = sqrt(3) H).
#include <cstddef>
#include <vector>

#include "tdem/sim/simulation.hpp"
#include "tdem/thermal/conductance_graph.hpp"
#include "tdem/thermal/steady_state.hpp"
#include "tdem/wall/wall.hpp"

namespace tdem {

enum class ConductivityMethod {
  automatic,  ///< walls when the packing has exactly the two walls described below, else slabs
  slabs,      ///< particles in a slab at each end along the axis are held at T_hot / T_cold
  walls       ///< two opposite plane walls normal to the axis, the only fixed-temperature ones
};

struct EffectiveConductivityOptions {
  int axis = 0;  ///< direction of the heat flow, 0 .. D-1
  ConductivityMethod method = ConductivityMethod::automatic;
  /// slab thickness as a fraction of the extent of the particle centres along the axis [-]
  double slab_fraction = 0.1;
  double hot_temperature = 301.0;   ///< at the low end of the axis [K]
  double cold_temperature = 300.0;  ///< at the high end of the axis [K]
  /// A: 3D [m^2], 2D [m]; 0 = the bounding box of the particles (centres +- radii) across
  /// the axis. Pass the die's area for a walled packing. Edges make any default O(d/W)
  /// uncertain: a simple cubic lattice of N^2 columns is exact (N l + overlap), a triangular
  /// strip of N columns reads (N + 1/2) l for its width (N - 1/2) l.
  double cross_section = 0.0;
  SteadyStateOptions steady;
};

struct EffectiveConductivityResult {
  double conductivity = 0.0;    ///< k_e: 3D [W/(m K)], 2D per unit depth [W/K]
  double heat_flow = 0.0;       ///< Q, mean of what leaves the hot and enters the cold side [W]
  double flow_imbalance = 0.0;  ///< |Q_hot - Q_cold| / Q [-] (a check of the solve)
  double length = 0.0;          ///< L between the hot and the cold boundary [m]
  double cross_section = 0.0;   ///< A used: 3D [m^2], 2D [m]
  double temperature_difference = 0.0;  ///< T_hot - T_cold [K]
  bool used_walls = false;
  std::size_t hot_nodes = 0, cold_nodes = 0;  ///< held particles, or particles on each wall
  SteadyStateResult steady;
  std::vector<double> temperature;  ///< the steady-state field, per particle [K]
};

/// The tool on a frozen contact network: graph from Simulation::conductance_graph(), the
/// particle centres [m] and radii [m], and the walls (only their geometry and thermal kind
/// are used). Throws InputError when the setup cannot define a flux run (empty slab, bad
/// axis), NumericalError when the steady-state solve fails.
template <int D>
EffectiveConductivityResult effective_conductivity(const ConductanceGraph& graph,
                                                   const std::vector<Vec<D>>& centres,
                                                   const std::vector<double>& radii,
                                                   const std::vector<Wall<D>>& walls,
                                                   const EffectiveConductivityOptions& options);

/// The same on a simulation that has been set up (its last force evaluation's contacts).
template <int D>
EffectiveConductivityResult effective_conductivity(
    const Simulation<D>& sim, const EffectiveConductivityOptions& options = {});

}  // namespace tdem
