// The steady-state solver and the effective-conductivity tool on cases with exact answers.
#include <gtest/gtest.h>

#include <cmath>

#include "tdem/core/error.hpp"
#include "tdem/thermal/effective_conductivity.hpp"
#include "tdem/thermal/steady_state.hpp"
#include "tdem/validation/scenes.hpp"
#include "test_thermal_graphs.hpp"

namespace {

using namespace tdem;

TEST(ThermalSteadyState, ChainBetweenFixedEndsIsLinear) {
  const int n = 11;
  ConductanceGraph g =
      tdem::test::chain(std::vector<double>(n, 1.0), [](std::uint32_t) { return 0.3; });
  g.fixed[0] = g.fixed[n - 1] = 1;
  std::vector<double> t(n, 1000.0);
  t[0] = 400.0;
  t[n - 1] = 300.0;
  const SteadyStateResult r = solve_steady_state(g, t);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(t[i], 400.0 - 10.0 * i, 1e-9) << i;
  EXPECT_EQ(r.solved_nodes, static_cast<std::size_t>(n - 2));
  EXPECT_EQ(r.floating_nodes, 0u);
  EXPECT_GT(r.cg_iterations, 0);
}

TEST(ThermalSteadyState, UnequalBondsCarryOneFlux) {
  // bonds 1, 2, 4 W/K in series: drops in the ratio 4 : 2 : 1 of 70 K
  ConductanceGraph g = tdem::test::chain(std::vector<double>(4, 1.0),
                                         [](std::uint32_t k) { return std::pow(2.0, k); });
  g.fixed[0] = g.fixed[3] = 1;
  std::vector<double> t = {370.0, 0.0, 0.0, 300.0};
  solve_steady_state(g, t);
  EXPECT_NEAR(t[1], 330.0, 1e-9);
  EXPECT_NEAR(t[2], 310.0, 1e-9);
}

TEST(ThermalSteadyState, WallsSourcesAndFloatingNodes) {
  // node 0: source 2 W and a 0.5 W/K link to a 300 K wall -> 304 K; nodes 1-2: a pair with
  // no anchor, left alone
  ConductanceGraph g = tdem::test::empty_graph({1.0, 1.0, 1.0});
  tdem::test::set_bonds(g, {{1, 2, 1.0}});
  g.source[0] = 2.0;
  g.boundary_conductance[0] = 0.5;
  g.boundary_heat[0] = 0.5 * 300.0;
  std::vector<double> t = {0.0, 310.0, 320.0};
  const SteadyStateResult r = solve_steady_state(g, t);
  EXPECT_NEAR(t[0], 304.0, 1e-9);
  EXPECT_EQ(t[1], 310.0);
  EXPECT_EQ(t[2], 320.0);
  EXPECT_EQ(r.floating_nodes, 2u);
  // the Eigen backend gives the same
  std::vector<double> t2 = {0.0, 310.0, 320.0};
  SteadyStateOptions opt;
  opt.linear_solver = LinearSolver::eigen_cg;
  solve_steady_state(g, t2, opt);
  EXPECT_NEAR(t2[0], 304.0, 1e-9);
}

/// A simple cubic lattice of n^3 held spheres at spacing l with overlap delta.
Simulation<3> cubic_lattice(int n, double l, double delta) {
  Simulation<3> sim;
  const int mat = sim.materials.add(validation::make_material("iron", 2e11, 0.29, 7800, 0.5, 0.3));
  sim.materials.finalize(DampingModel::calibrated);
  sim.params.dt = 1.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const std::size_t p =
            sim.particles.add(Vec3{{i * l, j * l, k * l}}, 0.5 * (l + delta), mat);
        sim.particles.flags[p] |= kFixedMotion;
      }
  sim.setup();
  return sim;
}

TEST(ThermalEffectiveConductivity, SimpleCubicLatticeIsHOverL) {
  const double l = 1e-3, delta = 1e-6;
  const Simulation<3> sim = cubic_lattice(10, l, delta);
  const double h = 2.0 * 80.0 * std::sqrt(0.25 * (l + delta) * delta);  // 2 k sqrt(R* delta)
  for (int axis = 0; axis < 3; ++axis) {
    EffectiveConductivityOptions opt;
    opt.axis = axis;
    const EffectiveConductivityResult r = effective_conductivity(sim, opt);
    // default cross-section: (10 l + delta)^2 for 100 columns of bonds
    EXPECT_NEAR(r.conductivity / (h / l), 1.0, 5e-4) << axis;
    EXPECT_FALSE(r.used_walls);
    EXPECT_EQ(r.hot_nodes, 100u);
    EXPECT_NEAR(r.length, 9.0 * l, 1e-12);  // one layer held at each end
    EXPECT_LT(r.flow_imbalance, 1e-8);
  }
}

TEST(ThermalEffectiveConductivity, RejectsSetupsWithoutAFluxPath) {
  const Simulation<3> sim = cubic_lattice(3, 1e-3, 1e-6);
  EffectiveConductivityOptions opt;
  opt.axis = 3;
  EXPECT_THROW(effective_conductivity(sim, opt), InputError);
  opt.axis = 0;
  opt.method = ConductivityMethod::walls;  // there are no walls
  EXPECT_THROW(effective_conductivity(sim, opt), InputError);
  opt.method = ConductivityMethod::slabs;
  opt.hot_temperature = opt.cold_temperature;
  EXPECT_THROW(effective_conductivity(sim, opt), InputError);
}

}  // namespace
