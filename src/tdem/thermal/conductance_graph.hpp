#pragma once
// The frozen contact network of the relaxation stage (docs/MODEL.md §5): nodes are particles,
// edges are contacts with conductance H_ij, plus per-node links to fixed-temperature
// reservoirs (walls) and constant sources (heat-flux walls).
#include <algorithm>
#include <cstdint>
#include <vector>

namespace tdem {

struct ConductanceGraph {
  /// CSR adjacency, symmetric: every edge is stored in both rows.
  std::vector<std::uint32_t> offsets;        ///< size N + 1
  std::vector<std::uint32_t> neighbors;      ///< partner node per entry
  std::vector<double> conductance;           ///< H_ij per entry [W/K]
  std::vector<double> heat_capacity;         ///< m_i c_i per node [J/K]
  std::vector<double> boundary_conductance;  ///< sum of H to fixed-temperature walls [W/K]
  std::vector<double> boundary_heat;         ///< sum of H T_wall to those walls [W]
  std::vector<double> source;                ///< constant heat inflow per node [W]
  std::vector<std::uint8_t> fixed;           ///< 1: temperature held (a thermostat node)

  std::size_t nodes() const { return heat_capacity.size(); }
  std::size_t edges() const { return neighbors.size() / 2; }

  /// Net heat inflow of every node at temperatures T [K] into rate [W] (fixed nodes too).
  void heat_rates(const std::vector<double>& temperature, std::vector<double>& rate) const {
    const std::size_t n = nodes();
    rate.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      double q = source[i] + boundary_heat[i] - boundary_conductance[i] * temperature[i];
      for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k)
        q += conductance[k] * (temperature[neighbors[k]] - temperature[i]);
      rate[i] = q;
    }
  }

  /// Heat content sum m_i c_i T_i over the free (not fixed) nodes at temperatures T [K]
  /// [J]: what the relaxation solvers conserve, up to the heat that flows in.
  double heat_content(const std::vector<double>& temperature) const {
    double e = 0.0;
    for (std::size_t i = 0; i < nodes(); ++i)
      if (!fixed[i]) e += heat_capacity[i] * temperature[i];
    return e;
  }

  /// Explicit stability limit min_i m_i c_i / (sum_j H_ij + H_boundary) [s].
  double explicit_step_limit() const {
    double limit = 1e300;
    for (std::size_t i = 0; i < nodes(); ++i) {
      if (fixed[i]) continue;
      double h = boundary_conductance[i];
      for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) h += conductance[k];
      if (h > 0.0) limit = std::min(limit, heat_capacity[i] / h);
    }
    return limit;
  }
};

}  // namespace tdem
