#include "tdem/thermal/effective_conductivity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "tdem/core/error.hpp"

namespace tdem {

namespace {

constexpr const char* kKey = "effective_conductivity";

InputError bad(const std::string& message) {
  return InputError("", 0, kKey, message);
}

/// The two walls of a wall-driven flux run, when the packing has them: plane walls with
/// normals +axis (hot, low end) and -axis (cold, high end), the only fixed-temperature ones.
template <int D>
bool find_flux_walls(const std::vector<Wall<D>>& walls, int axis, int& hot, int& cold) {
  hot = cold = -1;
  int fixed = 0;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const Wall<D>& w = walls[k];
    if (w.thermal != WallThermal::fixed_temperature) continue;
    ++fixed;
    if (w.kind != WallKind::plane) continue;
    const double along = w.normal[axis] / norm(w.normal);
    if (along > 1.0 - 1e-9) hot = static_cast<int>(k);
    if (along < -1.0 + 1e-9) cold = static_cast<int>(k);
  }
  return fixed == 2 && hot >= 0 && cold >= 0;
}

}  // namespace

template <int D>
EffectiveConductivityResult effective_conductivity(const ConductanceGraph& graph,
                                                   const std::vector<Vec<D>>& centres,
                                                   const std::vector<double>& radii,
                                                   const std::vector<Wall<D>>& walls,
                                                   const EffectiveConductivityOptions& opt) {
  const std::size_t n = graph.nodes();
  if (opt.axis < 0 || opt.axis >= D) throw bad("axis must be 0 .. " + std::to_string(D - 1));
  if (n == 0 || centres.size() != n || radii.size() != n)
    throw bad("the packing has no particles (or centres/radii do not match the graph)");
  const double d_t = opt.hot_temperature - opt.cold_temperature;
  if (!(std::abs(d_t) > 0.0)) throw bad("hot and cold temperatures must differ");
  const int axis = opt.axis;

  int hot_wall = -1, cold_wall = -1;
  const bool walls_ok = find_flux_walls(walls, axis, hot_wall, cold_wall);
  bool use_walls = opt.method == ConductivityMethod::walls ||
                   (opt.method == ConductivityMethod::automatic && walls_ok);
  if (use_walls && !walls_ok)
    throw bad("the walls method needs exactly two fixed-temperature plane walls normal to axis " +
              std::to_string(axis));

  Vec<D> lo, hi, outer_lo, outer_hi;  // bounding boxes of the centres and of the particles
  for (int d = 0; d < D; ++d) {
    lo[d] = outer_lo[d] = std::numeric_limits<double>::max();
    hi[d] = outer_hi[d] = std::numeric_limits<double>::lowest();
  }
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) {
      lo[d] = std::min(lo[d], centres[i][d]);
      hi[d] = std::max(hi[d], centres[i][d]);
      outer_lo[d] = std::min(outer_lo[d], centres[i][d] - radii[i]);
      outer_hi[d] = std::max(outer_hi[d], centres[i][d] + radii[i]);
    }
  EffectiveConductivityResult res;
  res.used_walls = use_walls;
  res.temperature_difference = d_t;
  res.cross_section = opt.cross_section;
  if (!(res.cross_section > 0.0)) {
    res.cross_section = 1.0;
    for (int d = 0; d < D; ++d)
      if (d != axis) res.cross_section *= outer_hi[d] - outer_lo[d];
    if (!(res.cross_section > 0.0))
      throw bad("the packing has no extent across the axis; give cross_section");
  }

  // the measurement graph: conduction through the packing only
  ConductanceGraph g = graph;
  std::fill(g.source.begin(), g.source.end(), 0.0);
  std::fill(g.fixed.begin(), g.fixed.end(), 0);
  std::vector<double>& t = res.temperature;
  t.assign(n, 0.5 * (opt.hot_temperature + opt.cold_temperature));
  std::vector<std::uint8_t> role(n, 0);  // 1 hot, 2 cold
  if (use_walls) {
    const Wall<D>& wh = walls[hot_wall];
    const Wall<D>& wc = walls[cold_wall];
    res.length = wc.point[axis] - wh.point[axis];
    for (std::size_t i = 0; i < n; ++i) {
      if (!(g.boundary_conductance[i] > 0.0)) continue;
      role[i] = std::abs(wh.clearance(centres[i])) <= std::abs(wc.clearance(centres[i])) ? 1 : 2;
      const double t_wall = role[i] == 1 ? opt.hot_temperature : opt.cold_temperature;
      g.boundary_heat[i] = g.boundary_conductance[i] * t_wall;
    }
  } else {
    if (!(opt.slab_fraction > 0.0 && opt.slab_fraction < 0.5))
      throw bad("slab_fraction must be in (0, 0.5)");
    const double extent = hi[axis] - lo[axis];
    const double s = opt.slab_fraction * extent, eps = 1e-9 * extent;
    std::fill(g.boundary_conductance.begin(), g.boundary_conductance.end(), 0.0);
    std::fill(g.boundary_heat.begin(), g.boundary_heat.end(), 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const double x = centres[i][axis];
      role[i] = x <= lo[axis] + s + eps ? 1 : x >= hi[axis] - s - eps ? 2 : 0;
      if (role[i]) {
        g.fixed[i] = 1;
        t[i] = role[i] == 1 ? opt.hot_temperature : opt.cold_temperature;
      }
    }
    // L: between the mean centres of the held particles that face the rest of the packing
    double face[3] = {0, 0, 0}, count[3] = {0, 0, 0};
    for (std::size_t i = 0; i < n; ++i) {
      if (!role[i]) continue;
      for (std::uint32_t k = g.offsets[i]; k < g.offsets[i + 1]; ++k)
        if (role[g.neighbors[k]] != role[i] && g.conductance[k] > 0.0) {
          face[role[i]] += centres[i][axis];
          count[role[i]] += 1.0;
          break;
        }
    }
    if (count[1] == 0.0 || count[2] == 0.0)
      throw bad("a slab does not touch the rest of the packing (no conducting contacts)");
    res.length = face[2] / count[2] - face[1] / count[1];
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (role[i] == 1) ++res.hot_nodes;
    if (role[i] == 2) ++res.cold_nodes;
  }
  if (res.hot_nodes == 0 || res.cold_nodes == 0)
    throw bad("no particle is held at one of the two ends");

  res.steady = solve_steady_state(g, t, opt.steady);

  double q_hot = 0.0, q_cold = 0.0;  // [W]
  for (std::size_t i = 0; i < n; ++i) {
    if (!role[i]) continue;
    const double t_end = role[i] == 1 ? opt.hot_temperature : opt.cold_temperature;
    double q = 0.0;  // out of the end into the packing [W]
    if (use_walls) {
      q = g.boundary_conductance[i] * (t_end - t[i]);
    } else {
      for (std::uint32_t k = g.offsets[i]; k < g.offsets[i + 1]; ++k)
        if (role[g.neighbors[k]] != role[i]) q += g.conductance[k] * (t_end - t[g.neighbors[k]]);
    }
    (role[i] == 1 ? q_hot : q_cold) += role[i] == 1 ? q : -q;
  }
  res.heat_flow = 0.5 * (q_hot + q_cold);
  res.flow_imbalance =
      res.heat_flow != 0.0 ? std::abs(q_hot - q_cold) / std::abs(res.heat_flow) : 0.0;
  res.conductivity = res.heat_flow * res.length / (res.cross_section * d_t);
  return res;
}

template <int D>
EffectiveConductivityResult effective_conductivity(const Simulation<D>& sim,
                                                   const EffectiveConductivityOptions& options) {
  return effective_conductivity<D>(sim.conductance_graph(), sim.particles.x, sim.particles.radius,
                                   sim.walls, options);
}

template EffectiveConductivityResult effective_conductivity<2>(const ConductanceGraph&,
                                                               const std::vector<Vec2>&,
                                                               const std::vector<double>&,
                                                               const std::vector<Wall<2>>&,
                                                               const EffectiveConductivityOptions&);
template EffectiveConductivityResult effective_conductivity<3>(const ConductanceGraph&,
                                                               const std::vector<Vec3>&,
                                                               const std::vector<double>&,
                                                               const std::vector<Wall<3>>&,
                                                               const EffectiveConductivityOptions&);
template EffectiveConductivityResult effective_conductivity<2>(const Simulation<2>&,
                                                               const EffectiveConductivityOptions&);
template EffectiveConductivityResult effective_conductivity<3>(const Simulation<3>&,
                                                               const EffectiveConductivityOptions&);

}  // namespace tdem
