// The explicit thermal stability limit min_i m_i c_i / sum_j H_ij: computed on demand from
// the contacts' conductances, equal to a brute-force sum over the conductance graph; its
// cheap lower bound (thermal_step_bound) below it; and the step's stability check taking the
// exact limit whenever a thermal step exceeds the bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "tdem/core/error.hpp"
#include "tdem/sim/simulation.hpp"
#include "tdem/validation/scenes.hpp"

namespace {

using namespace tdem;

/// A small FCC packing of slightly unequal spheres, held in place (neighbours overlapping by
/// ~4 um, so the conductances differ), on a floor at 400 K, 300 K inside; a conductivity
/// that puts the thermal limit near 1e-4 s. two_materials: every other sphere of a second
/// material, stiffer and conducting less.
Simulation<3> conducting_packing(bool two_materials = false) {
  Simulation<3> sim;
  Material m = validation::make_material("iron", 1e8, 0.29, 7800, 0.5, 0.3);
  m.conductivity = 2.0e5;  // [W/(m K)]
  m.specific_heat = 450.0;
  sim.materials.add(m);
  Material hard = validation::make_material("hard", 3e8, 0.22, 7800, 0.5, 0.3);
  hard.conductivity = 0.5e5;  // [W/(m K)]
  hard.specific_heat = 450.0;
  if (two_materials) sim.materials.add(hard);
  sim.materials.finalize(DampingModel::calibrated);
  const double a = 2.0e-3 * std::sqrt(2.0), r = 1.002e-3;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        if ((i + j + k) % 2) continue;
        const Vec3 x{{i * a / 2, j * a / 2, k * a / 2}};
        const int material = two_materials ? (i / 2) % 2 : 0;
        const std::size_t p = sim.particles.add(x, r * (1.0 + 0.001 * u(rng)), material, 300.0);
        sim.particles.flags[p] |= kFixedMotion;  // held: the network, and the limit, stay
      }
  Wall<3> floor;
  floor.point = Vec3{{0, 0, -0.999e-3}};
  floor.normal = Vec3{{0, 0, 1}};
  floor.material = 0;
  floor.thermal = WallThermal::fixed_temperature;
  floor.temperature = 400.0;
  sim.walls.push_back(floor);
  sim.params.dt = 1e-8;
  sim.params.skin = 2e-4;
  sim.params.threads = 1;
  sim.setup();
  return sim;
}

/// min_i C_i / (sum of i's conductances) from the conductance graph, walls included.
double brute_force_limit(const Simulation<3>& sim) {
  const ConductanceGraph g = sim.conductance_graph();
  double limit = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < g.offsets.size(); ++i) {
    double sum = g.boundary_conductance[i];
    for (std::uint32_t k = g.offsets[i]; k < g.offsets[i + 1]; ++k) sum += g.conductance[k];
    if (sum > 0.0) limit = std::min(limit, g.heat_capacity[i] / sum);
  }
  return limit;
}

TEST(ThermalLimit, EqualsTheBruteForceSumAndTheBoundIsBelowIt) {
  Simulation<3> sim = conducting_packing();
  sim.run(20);
  const double limit = sim.thermal_step_limit();
  ASSERT_TRUE(std::isfinite(limit));
  EXPECT_NEAR(limit, brute_force_limit(sim), 1e-12 * limit);
  // the particles' conductances differ, so the bound is strictly below the limit
  EXPECT_GT(sim.thermal_step_bound(), 0.0);
  EXPECT_LT(sim.thermal_step_bound(), limit);
  // a hand-made move: the next evaluation's limit follows it, not the cached one
  for (auto& x : sim.particles.x) x[2] *= 1.0 - 2e-4;  // a slight squeeze towards the floor
  sim.run(1);
  EXPECT_LT(sim.thermal_step_limit(), limit);
  EXPECT_NEAR(sim.thermal_step_limit(), brute_force_limit(sim), 1e-12 * limit);
}

// The list keeps no conductance column: a slot's conductance is taken from its tangential
// stiffness (both proportional to the contact radius). The graph must still hold H = 2 k_ij
// a' for every touching pair, a' the contact radius sqrt(R* delta) times the contact radius
// factor, with two materials of different stiffness and conductivity.
TEST(ThermalLimit, GraphConductancesAreTwoKTimesTheContactRadius) {
  Simulation<3> sim = conducting_packing(true);
  sim.run(3);
  const ConductanceGraph g = sim.conductance_graph();
  const auto& p = sim.particles;
  int checked = 0, mixed = 0;
  for (std::size_t i = 0; i + 1 < g.offsets.size(); ++i)
    for (std::uint32_t k = g.offsets[i]; k < g.offsets[i + 1]; ++k) {
      const std::uint32_t j = g.neighbors[k];
      const double ri = p.radius[i], rj = p.radius[j];
      const double delta = ri + rj - norm(p.x[j] - p.x[i]);
      ASSERT_GT(delta, 0.0) << "graph link between spheres apart: " << i << " " << j;
      const double a = std::sqrt(ri * rj / (ri + rj) * delta);
      const double k_ij = sim.materials.pair(p.material[i], p.material[j]).conductivity;
      const double expected = 2.0 * k_ij * a * sim.params.contact.contact_radius_factor;
      EXPECT_NEAR(g.conductance[k], expected, 1e-10 * expected) << i << " " << j;
      ++checked;
      mixed += p.material[i] != p.material[j];
    }
  EXPECT_GT(checked, 500);
  EXPECT_GT(mixed, 100);
}

TEST(ThermalLimit, AThermalStepBetweenTheBoundAndTheLimitIsAccepted) {
  Simulation<3> sim = conducting_packing();
  sim.run(5);
  const double bound = sim.thermal_step_bound(), limit = sim.thermal_step_limit();
  ASSERT_LT(bound, 0.97 * limit);
  sim.params.thermal_substep = false;  // an unstable step is an error, not sub-steps
  // 1e-8 s steps: thermal steps of 0.97 and 1.03 limits (held particles: the limit stays)
  sim.params.thermal_interval = static_cast<int>(std::floor(0.97 * limit / sim.params.dt));
  ASSERT_GT(sim.params.dt * sim.params.thermal_interval, bound);
  EXPECT_NO_THROW(sim.run(2 * sim.params.thermal_interval));
  sim.params.thermal_interval = static_cast<int>(std::ceil(1.03 * limit / sim.params.dt));
  EXPECT_THROW(sim.run(2 * sim.params.thermal_interval), NumericalError);
}

// A thermal step beyond the limit, split into stable sub-steps: exactly the same explicit
// steps on the frozen network (the conductance graph: contacts and the 400 K floor) taken by
// hand, sub-step after sub-step, and the heat the floor gave equals the particles' gain.
TEST(ThermalLimit, SubStepsAreExplicitStepsOnTheFrozenNetwork) {
  Simulation<3> sim = conducting_packing();
  sim.run(1);
  const double limit = sim.thermal_step_limit();
  sim.params.thermal_substep = true;
  sim.params.thermal_interval = static_cast<int>(std::ceil(2.5 * limit / sim.params.dt));
  const ConductanceGraph g = sim.conductance_graph();
  std::vector<double> t = sim.particles.temperature;
  const double heat_before = sim.ledger().heat_particles, wall_before = sim.walls[0].heat;
  const long substeps_before = sim.thermal_substeps();
  while (sim.thermal_substeps() == substeps_before) sim.step();  // one sub-stepped update
  const long n = sim.thermal_substeps() - substeps_before;
  ASSERT_GE(n, 3);  // 2.5 limits at 0.9 of the limit each
  const double h = sim.params.thermal_interval * sim.params.dt / n;  // [s]
  for (long s = 0; s < n; ++s) {
    std::vector<double> next = t;
    for (std::size_t i = 0; i + 1 < g.offsets.size(); ++i) {
      double q = g.boundary_heat[i] - g.boundary_conductance[i] * t[i] + g.source[i];  // [W]
      for (std::uint32_t k = g.offsets[i]; k < g.offsets[i + 1]; ++k)
        q += g.conductance[k] * (t[g.neighbors[k]] - t[i]);
      next[i] = t[i] + h * q / g.heat_capacity[i];
    }
    t = next;
  }
  double rise = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) rise = std::max(rise, t[i] - 300.0);
  ASSERT_GT(rise, 1.0);  // [K]: the floor heated the bottom layer
  for (std::size_t i = 0; i < t.size(); ++i)
    EXPECT_NEAR(sim.particles.temperature[i], t[i], 1e-9 * rise) << i;
  const double gained = sim.ledger().heat_particles - heat_before;
  EXPECT_NEAR(-(sim.walls[0].heat - wall_before), gained, 1e-9 * gained);
}

}  // namespace
