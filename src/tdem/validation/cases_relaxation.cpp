// Relaxation-stage verification cases (docs/MODEL.md §7.7, issue 4): the line-source solution on
// a triangular lattice, the lattice's effective conductivity from a flux run, and the
// explicit and implicit relaxation solvers against each other.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "tdem/sim/log_fit.hpp"
#include "tdem/sim/probe.hpp"
#include "tdem/thermal/effective_conductivity.hpp"
#include "tdem/thermal/explicit_relaxation.hpp"
#include "tdem/thermal/implicit_relaxation.hpp"
#include "tdem/thermal/lattice_packing.hpp"
#include "tdem/thermal/line_source.hpp"
#include "tdem/validation/scenes.hpp"
#include "tdem/validation/validation.hpp"

namespace tdem::validation {
namespace {

constexpr double kSpacing = 1e-3;             // l [m]
constexpr double kOverlap = 1e-3 * kSpacing;  // 2R - l [m]

/// Iron disks (k = 80 W/(m K), c = 450 J/(kg K)) of radius (l + overlap)/2 in a lattice.
TriangularLattice iron_lattice(Simulation<2>& sim) {
  const int mat = sim.materials.add(make_material("iron", 2e11, 0.29, 7800.0, 0.5, 0.3));
  sim.materials.finalize(DampingModel::calibrated);
  sim.params.dt = 1.0;  // no mechanical step is taken
  TriangularLattice lat;
  lat.spacing = kSpacing;
  lat.radius = 0.5 * (kSpacing + kOverlap);
  lat.material = mat;
  return lat;
}

/// Bond conductance H = 2 k a, a = sqrt(R* delta) of two lattice disks [W/K].
double lattice_bond_conductance(const Simulation<2>& sim, const TriangularLattice& lat) {
  const double k = sim.materials.pair(lat.material, lat.material).conductivity;
  return 2.0 * k * std::sqrt(0.5 * lat.radius * kOverlap);
}

/// Largest |H_ij / H - 1| over the graph's bonds [-].
double worst_bond_error(const ConductanceGraph& g, double h) {
  double worst = 0.0;
  for (const double c : g.conductance) worst = std::max(worst, std::abs(c / h - 1.0));
  return worst;
}

/// Nodes within `radius` spacings of the centre that do not have exactly six bonds.
int irregular_nodes(const Simulation<2>& sim, const ConductanceGraph& g, std::size_t centre,
                    double radius) {
  int count = 0;
  const double cut = radius * kSpacing;
  for (std::size_t i = 0; i < g.nodes(); ++i)
    if (norm2(sim.particles.x[i] - sim.particles.x[centre]) <= cut * cut &&
        g.offsets[i + 1] - g.offsets[i] != 6)
      ++count;
  return count;
}

/// The probe at lattice distance r = m l from the node at `centre`: the six nodes at that
/// distance along the lattice directions, each found as the particle containing the point.
Probe ring_probe(const Simulation<2>& sim, std::size_t centre, int m) {
  std::vector<std::uint32_t> members;
  const Vec2 c = sim.particles.x[centre];
  for (int k = 0; k < 6; ++k) {
    const double phi = k * std::numbers::pi / 3.0;
    const Vec2 point = c + m * kSpacing * Vec2{{std::cos(phi), std::sin(phi)}};
    const Probe p = Probe::at_point("node", sim.particles, point);
    for (const std::uint32_t i : p.members())
      if (norm(sim.particles.x[i] - point) < 1e-6 * kSpacing) members.push_back(i);
  }
  return Probe::of_particles("r = " + std::to_string(m) + " l", members,
                             sim.particles.heat_capacity);
}

/// A constant source q at the centre node of a disk-shaped patch of the lattice; probes at
/// 5, 10 and 20 l follow q/(4 pi k_e) E1(r^2/(4 D t)), k_e = sqrt(3) H, D = 3 H l^2/(2 m c).
///
/// Size: the patch has radius 120 l (52,000 disks). At t_max = 2000 l^2/D heat has spread
/// over sqrt(4 D t_max) = 89 l and E1(R^2/(4 D t_max)) = E1(1.8) = 0.058, but the probes see
/// the adiabatic edge only through the heat it reflects, from ~2R away: measured with a plain
/// explicit lattice integration (dt = 0.015 l^2/D), a radius of 150 l changes the probes at
/// t_max by 0.02%, 0.03% and 0.06% (r = 5, 10, 20 l); a radius of 100 l would add 0.6%.
///
/// Time integration: BDF2 with steps growing by 5% from 0.01 l^2/D, CG to 1e-10. That
/// explicit integration, whose time error is negligible, departs from the continuum by at
/// most -0.41%, -0.47%, -0.12% at 5, 10, 20 l (the lattice's own error, largest at early
/// times); this case reports 0.41%, 0.52%, 0.15%, so BDF2 adds at most ~0.05%. Backward
/// Euler would need ~1% steps (4x the cost) for the same accuracy.
std::vector<Row> lattice_line_source_case() {
  const std::string name = "lattice_line_source";
  Simulation<2> sim;
  TriangularLattice lat = iron_lattice(sim);
  const std::size_t centre = add_lattice_disk(sim, lat, 120.0 * kSpacing);
  sim.setup();
  ConductanceGraph graph = sim.conductance_graph();
  const double h = lattice_bond_conductance(sim, lat);
  const double mc = sim.particles.heat_capacity[centre];
  const double k_e = std::sqrt(3.0) * h;                          // [W/K]
  const double diffusivity = 1.5 * h * kSpacing * kSpacing / mc;  // [m^2/s]
  const double t_unit = kSpacing * kSpacing / diffusivity;        // l^2/D [s]
  const double q = 0.1;                                           // [W]
  graph.source[centre] = q;

  const int radii[3] = {5, 10, 20};
  std::vector<Probe> probes;
  for (const int m : radii) probes.push_back(ring_probe(sim, centre, m));

  ImplicitOptions opt;
  opt.scheme = ImplicitScheme::bdf2;
  opt.first_step = 0.01 * t_unit;
  opt.growth = 1.05;
  opt.cg_tolerance = 1e-10;
  ImplicitRelaxation solver(graph, opt);
  std::vector<double> t = sim.particles.temperature;
  const double t0 = t[centre], e0 = graph.heat_content(t);
  const std::vector<double> times = log_time_grid(20.0 * t_unit, 2000.0 * t_unit, 20.0);
  double worst[3] = {0.0, 0.0, 0.0};
  std::vector<double> fit_t, fit_rise;
  advance_through(solver, t, times, [&](double time, const std::vector<double>& temp) {
    for (int k = 0; k < 3; ++k) {
      const double r = radii[k] * kSpacing;
      if (r * r / (4.0 * diffusivity * time) > 2.0) continue;
      const double expected = line_source_rise(q, k_e, diffusivity, r, time);
      const double rise = probes[k].temperature(temp) - t0;
      worst[k] = std::max(worst[k], std::abs(rise - expected) / expected);
    }
    fit_t.push_back(time);
    fit_rise.push_back(probes[0].temperature(temp) - t0);
  });
  const LogFit fit = fit_log_law(fit_t, fit_rise, 200.0 * t_unit, 2000.0 * t_unit);

  std::vector<Row> rows;
  rows.push_back(at_most(name, "worst |H_ij / (2 k a) - 1| over the bonds [-]",
                         worst_bond_error(graph, h), 1e-9));
  rows.push_back(at_most(name, "nodes within 100 l of the source without six bonds [-]",
                         static_cast<double>(irregular_nodes(sim, graph, centre, 100.0)), 0.0));
  for (int k = 0; k < 3; ++k)
    rows.push_back(at_most(name,
                           "worst relative error of dT at r = " + std::to_string(radii[k]) +
                               " l vs line source, t in [20, 2000] l^2/D, r^2/(4Dt) <= 2 [-]",
                           worst[k], 0.01));
  rows.push_back(compare(name, "log-law slope A at r = 5 l, t in [200, 2000] l^2/D [K]",
                         q / (4.0 * std::numbers::pi * k_e), fit.slope, 0.03));
  rows.push_back(compare(name, "heat content gain / (q t) [-]", 1.0,
                         (graph.heat_content(t) - e0) / (q * solver.time()), 1e-8));
  return rows;
}

/// A strip of 60 x 41 lattice nodes, heat flowing across the rows (axis y). Slabs: the
/// steady state is linear row by row (every node has as many bonds up as down), so the
/// tool must return k_e = sqrt(3) H to solver precision. Walls: the same strip between two
/// fixed-temperature walls that each overlap their row by the bond overlap; the heat flow
/// is that of the series wall - (40 row gaps of 2 * 60 - 1 bonds) - wall, up to ~1e-4: the
/// two end nodes of the first and last rows have one bond fewer towards the next row, so
/// those rows are not exactly isothermal when they are free.
std::vector<Row> effective_conductivity_case() {
  const std::string name = "effective_conductivity";
  constexpr int kColumns = 60, kRows = 41;
  Simulation<2> sim;
  TriangularLattice lat = iron_lattice(sim);
  add_lattice_strip(sim, lat, kColumns, kRows);
  const double h_row = kSpacing * std::sqrt(3.0) / 2.0;
  // walls below row 0 and above the last row, each overlapping its row's disks by kOverlap
  for (int side = 0; side < 2; ++side) {
    Wall<2> w;
    w.name = side == 0 ? "hot" : "cold";
    w.material = lat.material;
    w.thermal = WallThermal::fixed_temperature;
    w.normal = Vec2{{0.0, side == 0 ? 1.0 : -1.0}};
    w.point = Vec2{
        {0.0, side == 0 ? -lat.radius + kOverlap : (kRows - 1) * h_row + lat.radius - kOverlap}};
    sim.walls.push_back(w);
  }
  sim.setup();
  const double h = lattice_bond_conductance(sim, lat);
  const double k = sim.materials.pair(lat.material, lat.material).conductivity;
  const double h_wall = 2.0 * k * std::sqrt(lat.radius * kOverlap);  // R* = R at a wall

  EffectiveConductivityOptions opt;
  opt.axis = 1;
  opt.method = ConductivityMethod::slabs;
  opt.hot_temperature = 310.0;
  opt.cold_temperature = 300.0;
  // the strip's width: rows of 60 nodes, every other one shifted by l/2 (the default, the
  // particles' bounding box, would read (60 + 1/2) l and k_e 1.7% low: an edge effect)
  opt.cross_section = (kColumns - 0.5) * kSpacing;
  const EffectiveConductivityResult slabs = effective_conductivity(sim, opt);
  opt.method = ConductivityMethod::automatic;  // finds the two fixed-temperature walls
  const EffectiveConductivityResult walls = effective_conductivity(sim, opt);
  const double resistance = 2.0 / (kColumns * h_wall) + (kRows - 1) / ((2.0 * kColumns - 1) * h);
  return {compare(name, "k_e of the triangular lattice, slabs [W/K] vs sqrt(3) H",
                  std::sqrt(3.0) * h, slabs.conductivity, 0.01),
          at_most(name, "slabs: |Q_hot - Q_cold| / Q [-]", slabs.flow_imbalance, 1e-8),
          compare(name, "walls: heat flow [W] vs the series resistance", 10.0 / resistance,
                  walls.heat_flow, 1e-3),
          at_most(name, "walls: |Q_hot - Q_cold| / Q [-]", walls.flow_imbalance, 1e-8),
          compare(name, "walls: the method chosen automatically is walls [-]", 1.0,
                  walls.used_walls ? 1.0 : 0.0, 0.0)};
}

/// A 2D compact (jittered polydisperse lattice of 48 x 48 disks, radii +-4%, centres +-2%,
/// adiabatic) with a hot disk of radius 6 l in the middle, relaxed for 1e5 explicit
/// stability limits (it is uniform after ~5e3; explicit cost grows with the run, implicit
/// cost with its logarithm). Forward Euler at 0.9 of the limit is the reference; backward
/// Euler (steps from 0.2 limits growing by 0.7%) and BDF2 (from one limit, growing by 10%)
/// must give the same probe rises at equal times, from 100 limits on (where the explicit
/// run's own time error, ~dt/(2t), is below 0.5%), in at least 50x fewer steps.
std::vector<Row> relax_explicit_vs_implicit_case() {
  const std::string name = "relax_explicit_vs_implicit";
  constexpr int kSide = 48;
  Simulation<2> sim;
  TriangularLattice lat = iron_lattice(sim);
  lat.radius = 0.51 * kSpacing;
  lat.radius_spread = 0.04;
  lat.jitter = 0.02;
  lat.seed = 11;
  add_lattice_strip(sim, lat, kSide, kSide);
  const double h_row = kSpacing * std::sqrt(3.0) / 2.0;
  const Vec2 mid{{0.5 * (kSide - 0.5) * kSpacing, 0.5 * (kSide - 1) * h_row}};
  for (std::size_t i = 0; i < sim.particles.size(); ++i)
    if (norm(sim.particles.x[i] - mid) < 6.0 * kSpacing) sim.particles.temperature[i] = 400.0;
  sim.setup();
  const ConductanceGraph graph = sim.conductance_graph();

  // probes: boxes at the hot centre and 10 and 20 spacings from it
  std::vector<Probe> probes;
  const double b = 1.5 * kSpacing;
  for (const double dx : {0.0, 10.0, 20.0}) {
    const Vec2 c = mid + Vec2{{dx * kSpacing, 0.0}};
    probes.push_back(Probe::in_box("x + " + std::to_string(static_cast<int>(dx)) + " l",
                                   sim.particles, c - Vec2{{b, b}}, c + Vec2{{b, b}}));
  }
  const double limit = graph.explicit_step_limit();
  const std::vector<double> times = log_time_grid(100.0 * limit, 1e5 * limit, 10.0);
  double heat_drift = 0.0;  // worst |E_end / E_0 - 1| of the three runs [-]
  auto run = [&](RelaxationSolver& solver) {
    std::vector<std::vector<double>> rises(probes.size());
    std::vector<double> t = sim.particles.temperature;
    const double e0 = graph.heat_content(t);
    std::vector<double> t0(probes.size());
    for (std::size_t k = 0; k < probes.size(); ++k) t0[k] = probes[k].temperature(t);
    advance_through(solver, t, times, [&](double, const std::vector<double>& temp) {
      for (std::size_t k = 0; k < probes.size(); ++k)
        rises[k].push_back(probes[k].temperature(temp) - t0[k]);
    });
    heat_drift = std::max(heat_drift, std::abs(graph.heat_content(t) / e0 - 1.0));
    return rises;
  };
  // pointwise relative difference wherever the reference rise is >= 10% of its largest value
  auto worst_difference = [&](const std::vector<std::vector<double>>& ref,
                              const std::vector<std::vector<double>>& other) {
    double worst = 0.0;
    for (std::size_t k = 0; k < ref.size(); ++k) {
      double scale = 0.0;
      for (const double r : ref[k]) scale = std::max(scale, std::abs(r));
      for (std::size_t s = 0; s < ref[k].size(); ++s)
        if (std::abs(ref[k][s]) >= 0.1 * scale)
          worst = std::max(worst, std::abs(other[k][s] - ref[k][s]) / std::abs(ref[k][s]));
    }
    return worst;
  };
  ExplicitRelaxation explicit_solver(graph);
  const auto reference = run(explicit_solver);
  ImplicitOptions be;
  be.first_step = 0.2 * limit;
  be.growth = 1.007;
  ImplicitRelaxation be_solver(graph, be);
  const auto be_rises = run(be_solver);
  ImplicitOptions bdf2;
  bdf2.scheme = ImplicitScheme::bdf2;
  bdf2.growth = 1.1;
  ImplicitRelaxation bdf2_solver(graph, bdf2);
  const auto bdf2_rises = run(bdf2_solver);
  auto ratio = [&](const RelaxationSolver& s) {
    return static_cast<double>(explicit_solver.stats().steps) /
           static_cast<double>(s.stats().steps);
  };
  return {
      at_most(name, "backward Euler: worst relative difference of probe rises vs explicit [-]",
              worst_difference(reference, be_rises), 0.01),
      at_least(name, "backward Euler: explicit steps / implicit steps [-]", 50.0, ratio(be_solver),
               0.0),
      at_most(name, "BDF2: worst relative difference of probe rises vs explicit [-]",
              worst_difference(reference, bdf2_rises), 0.01),
      at_least(name, "BDF2: explicit steps / implicit steps [-]", 50.0, ratio(bdf2_solver), 0.0),
      at_most(name, "worst relative change of sum m c T, adiabatic [-]", heat_drift, 1e-10)};
}

}  // namespace

void register_relaxation_cases(std::vector<Case>& cases) {
  cases.push_back({"lattice_line_source",
                   "point source in a triangular lattice: the 2D line-source solution",
                   lattice_line_source_case});
  cases.push_back({"effective_conductivity",
                   "steady flux run on a triangular lattice: k_e = sqrt(3) H",
                   effective_conductivity_case});
  cases.push_back({"relax_explicit_vs_implicit",
                   "explicit and implicit relaxation of a hot spot agree; implicit takes far "
                   "fewer steps",
                   relax_explicit_vs_implicit_case});
}

}  // namespace tdem::validation
