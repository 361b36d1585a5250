// The loader accepts the examples and the embedded default, fills defaults, builds a
// simulation, chooses the time step as documented, and writes a resolved file that loads
// back to the same configuration.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "tdem/scenario/default_scenario.hpp"
#include "tdem/scenario/scenario_builder.hpp"
#include "tdem/scenario/scenario_loader.hpp"
#include "tdem/scenario/scenario_writer.hpp"
#include "tdem/sim/time_step.hpp"
#include "test_scenario_helpers.hpp"

namespace {

using namespace tdem::scenario;

std::string example(const std::string& name) {
  return std::string(TDEM_SOURCE_DIR) + "/examples/" + name;
}

TEST(ScenarioLoader, AcceptsTheEmbeddedDefault) {
  const Scenario s = load_scenario_text(default_scenario_toml(), "<default>", ".");
  EXPECT_EQ(s.config.dimension(), 2);
  EXPECT_EQ(s.particles.size(), 800u);
  EXPECT_EQ(s.config.walls.size(), 4u);
  EXPECT_TRUE(s.config.thermal.enabled);
  EXPECT_EQ(s.config.simulation.mass_model_2d, tdem::MassModel2D::cylinder);
  ASSERT_TRUE(s.config.stages_given);
  ASSERT_EQ(s.config.stages.size(), 3u);
  EXPECT_EQ(s.config.stages.front().kind, tdem::StageKind::fill);
  ASSERT_EQ(s.config.stage_contact.size(), 3u);
  ASSERT_TRUE(s.config.stage_contact[0].friction);  // a frictionless (dense) fill
  EXPECT_EQ(*s.config.stage_contact[0].friction, 0.0);
  EXPECT_EQ(s.config.stages[1].kind, tdem::StageKind::impact);
  EXPECT_TRUE(s.config.stages[1].hold_hammer);
  EXPECT_EQ(s.config.stages.back().kind, tdem::StageKind::relax);
  EXPECT_EQ(s.config.probes.size(), 4u);
  EXPECT_TRUE(s.config.output.fit_rise);
  // its resolved form (scenario.resolved.toml) loads back to the same configuration
  const std::string resolved = resolved_scenario_toml(s.config);
  const Scenario back = load_scenario_text(resolved, "resolved.toml", ".");
  EXPECT_EQ(resolved_scenario_toml(back.config), resolved);
  EXPECT_TRUE(back.config.stages[1].hold_hammer);
  EXPECT_EQ(back.config.stage_contact[0].friction, s.config.stage_contact[0].friction);
}

TEST(ScenarioLoader, AcceptsEveryExample) {
  int found = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(TDEM_SOURCE_DIR) + "/examples")) {
    if (e.path().extension() != ".toml") continue;
    ++found;
    SCOPED_TRACE(e.path().string());
    const Scenario s = load_scenario_file(e.path().string());
    EXPECT_GT(s.particles.size(), 0u);
    const TimeStepChoice step = choose_time_step(s);
    EXPECT_GT(step.dt, 0.0);
  }
  EXPECT_GE(found, 2);
}

// The hysteretic example: the law and its keys reach the pair table, the step follows from
// the law's collision time pi/2 (sqrt(m*/k1) + sqrt(m*/k2)) of the smallest spheres, with no
// Rayleigh time, and the resolved scenario reads back the same.
TEST(ScenarioLoader, HystereticExampleTakesItsLawAndItsCollisionTime) {
  const Scenario s = load_scenario_file(example("hysteretic_settling_3d.toml"));
  const TimeStepChoice step = choose_time_step(s);
  double r_min = 1.0;
  for (const auto& p : s.particles) r_min = std::min(r_min, p.radius);
  const double m = 7850.0 * 4.0 / 3.0 * std::numbers::pi * r_min * r_min * r_min;
  // the wall contact (m* = m) is longer than two smallest spheres' (m* = m / 2)
  const double t_c = 0.5 * std::numbers::pi * (std::sqrt(0.5 * m / 2e4) + std::sqrt(0.5 * m / 8e4));
  EXPECT_NEAR(step.hertz_time, t_c, 1e-12 * t_c);
  EXPECT_EQ(step.collision_law, "hooke_hysteresis");
  EXPECT_FALSE(std::isfinite(step.rayleigh_time));
  EXPECT_NEAR(step.dt, t_c / tdem::scenario::kStepsPerCollision, 1e-12 * t_c);
  tdem::Simulation<3> sim;
  build_simulation<3>(s, step, sim);
  EXPECT_EQ(sim.materials.single_law(), 1);
  EXPECT_DOUBLE_EQ(sim.materials.pair(0, 0).law_constants[0], 2e4);
  EXPECT_DOUBLE_EQ(sim.materials.pair(0, 0).law_constants[1], 8e4);
  EXPECT_DOUBLE_EQ(sim.materials.pair(0, 0).law_constants[2], 5e3);
  const std::string resolved = resolved_scenario_toml(s.config);
  const Scenario back = load_scenario_text(resolved, "resolved.toml", ".");
  EXPECT_EQ(resolved_scenario_toml(back.config), resolved);
  EXPECT_EQ(back.config.materials[0].contact_law, 1);
}

TEST(ScenarioLoader, TwoDimensionalExampleBuildsASimulation) {
  const Scenario s = load_scenario_file(example("settling_2d.toml"));
  ASSERT_EQ(s.config.dimension(), 2);
  tdem::Simulation<2> sim;
  build_simulation<2>(s, choose_time_step(s), sim);
  EXPECT_EQ(sim.particles.size(), 400u);
  EXPECT_EQ(sim.walls.size(), 3u);
  EXPECT_EQ(sim.materials.size(), 2);
  EXPECT_DOUBLE_EQ(sim.params.gravity[1], -9.81);
  // the pair override applies to iron-steel only
  EXPECT_DOUBLE_EQ(sim.materials.pair(0, 1).friction, 0.3);
  EXPECT_DOUBLE_EQ(sim.materials.pair(0, 0).friction, 0.4);
  // contact radius correction (E_sim / E_real)^(1/3)
  EXPECT_NEAR(sim.params.contact.contact_radius_factor, std::cbrt(1e7 / 2e11), 1e-15);
  // the region heated the top band
  int hot = 0;
  for (std::size_t i = 0; i < sim.particles.size(); ++i) hot += sim.particles.temperature[i] > 310;
  EXPECT_GT(hot, 0);
  sim.setup();
  EXPECT_NO_THROW(sim.run(10));
}

TEST(ScenarioLoader, DefaultsAreFilledIn) {
  const Scenario s = load_scenario_text(tdem::test::kTinyScenario3D, "tiny.toml", ".");
  const auto& c = s.config;
  EXPECT_DOUBLE_EQ(c.simulation.dt_safety, 0.2);
  EXPECT_DOUBLE_EQ(c.simulation.impact_speed, 1.0);
  EXPECT_DOUBLE_EQ(c.simulation.gravity[2], -9.81);
  EXPECT_EQ(c.simulation.damping_model, tdem::DampingModel::calibrated);
  EXPECT_TRUE(c.thermal.enabled);
  EXPECT_TRUE(c.thermal.frictional_heat);
  EXPECT_FALSE(c.thermal.damping_heat);
  EXPECT_DOUBLE_EQ(c.thermal.initial_temperature, 300.0);
  EXPECT_DOUBLE_EQ(s.particles[0].temperature, 300.0);
  EXPECT_EQ(c.walls[0].thermal, tdem::WallThermal::adiabatic);
  EXPECT_DOUBLE_EQ(c.materials[0].poisson_ratio, tdem::Material{}.poisson_ratio);
}

TEST(ScenarioLoader, TimeStepIsTheSmallerOfBothLimits) {
  const Scenario s = load_scenario_text(tdem::test::kTinyScenario3D, "tiny.toml", ".");
  const TimeStepChoice c = choose_time_step(s);
  const tdem::Material& m = s.config.materials[0];
  EXPECT_DOUBLE_EQ(c.rayleigh_time, tdem::rayleigh_time(m, 0.001));
  // shortest collision: sphere on the (equally stiff) floor or sphere on sphere
  const double mass = particle_mass(s.config, m, 0.001);
  const double e_star = 1.0 / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus);
  const double t_pair = tdem::hertz_collision_time(0.5 * mass, 0.0005, e_star, 1.0);
  const double t_wall = tdem::hertz_collision_time(mass, 0.001, e_star, 1.0);
  EXPECT_DOUBLE_EQ(c.hertz_time, std::min(t_pair, t_wall));
  EXPECT_DOUBLE_EQ(c.dt, std::min(0.2 * c.rayleigh_time, c.hertz_time / 50.0));
  EXPECT_FALSE(c.explicit_dt);
}

TEST(ScenarioLoader, ExplicitTimeStepWins) {
  std::string text = tdem::test::kTinyScenario3D;
  text.replace(text.find("duration = 0.001"), 16, "duration = 0.001\ndt = 1e-7");
  const TimeStepChoice c = choose_time_step(load_scenario_text(text, "tiny.toml", "."));
  EXPECT_DOUBLE_EQ(c.dt, 1e-7);
  EXPECT_TRUE(c.explicit_dt);
}

TEST(ScenarioLoader, ResolvedScenarioLoadsBackTheSame) {
  tdem::test::ScratchDir dir;
  for (const std::string name : {"settling_2d.toml", "die_fill_3d.toml"}) {
    SCOPED_TRACE(name);
    const Scenario a = load_scenario_file(example(name));
    const std::string text = resolved_scenario_toml(a.config);
    const Scenario b = load_scenario_text(text, "resolved.toml", dir.path().string());
    EXPECT_EQ(resolved_scenario_toml(b.config), text);
    ASSERT_EQ(a.particles.size(), b.particles.size());
    for (std::size_t i = 0; i < a.particles.size(); ++i) {
      EXPECT_EQ(a.particles[i].x, b.particles[i].x);
      EXPECT_EQ(a.particles[i].radius, b.particles[i].radius);
      EXPECT_EQ(a.particles[i].temperature, b.particles[i].temperature);
    }
    EXPECT_EQ(choose_time_step(a).dt, choose_time_step(b).dt);
  }
}

TEST(ScenarioLoader, WallNormalsAreNormalised) {
  std::string text = tdem::test::kTinyScenario3D;
  text.replace(text.find("normal = [0, 0, 1]"), 18, "normal = [0, 0, 5]");
  const Scenario s = load_scenario_text(text, "tiny.toml", ".");
  EXPECT_DOUBLE_EQ(s.config.walls[0].normal[2], 1.0);
}

TEST(ScenarioLoader, RegionsSetTemperatureAndFlags) {
  std::string text = tdem::test::kTinyScenario3D;
  text +=
      "[[region]]\nmin = [-0.001, -0.001, 0]\nmax = [0.001, 0.001, 0.002]\n"
      "temperature = 500\nfixed = true\nfixed_temperature = true\n";
  const Scenario s = load_scenario_text(text, "tiny.toml", ".");
  EXPECT_DOUBLE_EQ(s.particles[0].temperature, 500.0);
  EXPECT_EQ(s.particles[0].flags, tdem::kFixedMotion | tdem::kFixedTemperature);
  EXPECT_DOUBLE_EQ(s.particles[1].temperature, 300.0);
  EXPECT_EQ(s.particles[1].flags, 0);
}

}  // namespace
