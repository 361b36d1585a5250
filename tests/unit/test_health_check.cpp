// The health check (issue #7, "Numerical trouble"): stable runs pass with the defaults for
// their whole length; an oversized step, an injected NaN, an escaping particle and a too
// soft contact are each found, with the right particle and a likely cause.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "tdem/sim/health_check.hpp"
#include "tdem/sim/time_step.hpp"
#include "tdem/validation/scenes.hpp"

namespace {

using namespace tdem;

constexpr double kG = 9.81;  // [m/s^2]

template <int D>
Wall<D> plane(const char* name, Vec<D> point, Vec<D> normal, int material) {
  Wall<D> w;
  w.name = name;
  w.point = point;
  w.normal = normal;
  w.material = material;
  return w;
}

/// 5 x 5 x 8 soft spheres (R = 1 mm +- 5 %, E = 0.1 GPa) on a loose lattice in an open-topped
/// box under gravity, ids 1000 + index; dt = factor x the engine's step rule at the speed of
/// a fall from the top.
Simulation<3> pile_3d(double dt_factor) {
  Simulation<3> sim;
  const int mat = sim.materials.add(validation::make_material("soft", 1e8, 0.29, 7800, 0.5, 0.3));
  sim.materials.finalize(DampingModel::calibrated);
  const double a = 2.2e-3, r = 1e-3, side = 5 * a;  // spacing, radius, box width [m]
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 5; ++i) {
        const std::size_t p =
            sim.particles.add(Vec3{{(i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a + 1e-4 * u(rng)}},
                              r * (1.0 + 0.05 * u(rng)), mat);
        sim.particles.id[p] = 1000 + static_cast<std::int64_t>(p);
        sim.particles.v[p] = Vec3{{0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng)}};
      }
  sim.walls.push_back(plane<3>("floor", Vec3{{0, 0, 0}}, Vec3{{0, 0, 1}}, mat));
  sim.walls.push_back(plane<3>("x0", Vec3{{0, 0, 0}}, Vec3{{1, 0, 0}}, mat));
  sim.walls.push_back(plane<3>("x1", Vec3{{side, 0, 0}}, Vec3{{-1, 0, 0}}, mat));
  sim.walls.push_back(plane<3>("y0", Vec3{{0, 0, 0}}, Vec3{{0, 1, 0}}, mat));
  sim.walls.push_back(plane<3>("y1", Vec3{{0, side, 0}}, Vec3{{0, -1, 0}}, mat));
  sim.params.gravity = Vec3{{0, 0, -kG}};
  const double r_min = 0.95 * r,
               m_min = 4.0 / 3.0 * std::numbers::pi * r_min * r_min * r_min * 7800;
  const double v0 = std::sqrt(2.0 * kG * 8 * a);
  sim.params.dt = dt_factor * recommended_time_step(sim.materials[mat], r_min, 0.2, v0,
                                                    sim.materials.pair(mat, mat).e_star, m_min);
  sim.setup();
  return sim;
}

/// A 2D bed of 8 hexagonal rows of 20 / 19 disks (R = 0.5 mm +- 1 %, E = 1 GPa, e = 0.1,
/// mu = 0.5; ids 500 + index) in a die (floor, two sides), struck from above by a free plane
/// hammer of `hammer_mass` at `speed`; dt = factor x the engine's step rule at the hammer
/// speed. The hammer is the last wall.
Simulation<2> hammer_2d(double speed, double dt_factor, double hammer_mass = 2e-3) {
  Simulation<2> sim;
  const int mat = sim.materials.add(validation::make_material("iron", 1e9, 0.29, 7800, 0.1, 0.5));
  sim.materials.finalize(DampingModel::calibrated);
  const double r = 0.5e-3, a = 2.0 * 1.01 * r, width = 20 * a;  // [m]
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double row = a * std::sqrt(3.0) / 2.0;
  for (int k = 0; k < 8; ++k)
    for (int i = 0; i < 20 - k % 2; ++i) {
      const std::size_t p = sim.particles.add(
          Vec2{{(i + 0.5 + 0.5 * (k % 2)) * a, a / 2 + k * row}}, r * (1.0 + 0.01 * u(rng)), mat);
      sim.particles.id[p] = 500 + static_cast<std::int64_t>(p);
    }
  sim.walls.push_back(plane<2>("floor", Vec2{{0, 0}}, Vec2{{0, 1}}, mat));
  sim.walls.push_back(plane<2>("left", Vec2{{0, 0}}, Vec2{{1, 0}}, mat));
  sim.walls.push_back(plane<2>("right", Vec2{{width, 0}}, Vec2{{-1, 0}}, mat));
  Wall<2> hammer = plane<2>("hammer", Vec2{{0, a + 7 * row + 1e-4}}, Vec2{{0, -1}}, mat);
  hammer.mass = hammer_mass;                // [kg]
  hammer.velocity = speed * hammer.normal;  // towards the bed [m/s]
  sim.walls.push_back(hammer);
  sim.params.gravity = Vec2{{0, -kG}};
  const double r_min = 0.99 * r,
               m_min = 4.0 / 3.0 * std::numbers::pi * r_min * r_min * r_min * 7800;
  sim.params.dt = dt_factor * recommended_time_step(sim.materials[mat], r_min, 0.2, speed,
                                                    sim.materials.pair(mat, mat).e_star, m_min);
  sim.setup();
  return sim;
}

/// Runs n steps with a monitor; returns the first diagnosis. Records the largest closure
/// growth / scale and overlap ratio seen (the margins of the defaults).
template <int D>
std::optional<HealthDiagnosis> run_monitored(Simulation<D>& sim, long n, HealthMonitor<D>& mon,
                                             double* peak_growth = nullptr,
                                             double* peak_overlap = nullptr) {
  for (long k = 0; k < n; ++k) {
    sim.step();
    if (peak_overlap) *peak_overlap = std::max(*peak_overlap, sim.stats().max_overlap_ratio);
    if (peak_growth && sim.step_count() % 100 == 0)
      *peak_growth = std::max(*peak_growth, std::abs(sim.closure_error()) /
                                                std::max(mon.reference().energy_scale, 1e-300));
    if (auto g = mon.after_step(sim)) return g;
  }
  return mon.check(sim);
}

TEST(HealthCheck, SettlingPile3dPassesWithTheDefaults) {
  Simulation<3> sim = pile_3d(1.0);
  HealthMonitor<3> mon(sim);
  double growth = 0.0, overlap = 0.0;
  const auto g = run_monitored(sim, 20000, mon, &growth, &overlap);
  EXPECT_FALSE(g) << g->message();
  EXPECT_LT(overlap, HealthLimits{}.max_overlap_ratio);
  EXPECT_GE(mon.checks(), 200);
  // the pile fell and settled onto the floor: many contacts, little motion left
  EXPECT_GT(sim.stats().particle_contacts, 300);
  EXPECT_GT(sim.stats().wall_contacts, 25);
  std::printf("3D pile: %ld steps, peak |closure| / scale %.3g, peak overlap %.3g\n",
              sim.step_count(), growth, overlap);
  EXPECT_LT(growth, 0.1 * HealthLimits{}.energy_growth);  // a wide margin to the default
}

TEST(HealthCheck, HammerImpact2dPassesWithTheDefaults) {
  // a light (0.2 g) hammer at 10 and 30 m/s and a heavy one (2 g, 3x the bed) at 10 m/s
  for (auto [speed, mass] : {std::pair{10.0, 2e-4}, std::pair{30.0, 2e-4}, std::pair{10.0, 2e-3}}) {
    Simulation<2> sim = hammer_2d(speed, 1.0, mass);
    HealthMonitor<2> mon(sim);
    double growth = 0.0, overlap = 0.0, v_min = speed;
    for (long k = 0; k < 12000; ++k) {  // 2.8 ms at 10 m/s: the blow and the rebound
      sim.step();
      overlap = std::max(overlap, sim.stats().max_overlap_ratio);
      v_min = std::min(v_min, dot(sim.walls.back().velocity, sim.walls.back().normal));
      if (sim.step_count() % 100 == 0)
        growth = std::max(growth, std::abs(sim.closure_error()) / mon.reference().energy_scale);
      const auto g = mon.after_step(sim);
      ASSERT_FALSE(g) << g->message();
    }
    EXPECT_FALSE(mon.check(sim));
    EXPECT_LT(v_min, 0.0) << speed;     // the hammer struck and turned
    EXPECT_GT(overlap, 0.05) << speed;  // a real blow
    std::printf("2D hammer %.1f g at %.0f m/s: peak |closure| / scale %.3g, peak overlap %.3g\n",
                1e3 * mass, speed, growth, overlap);
    EXPECT_LT(growth, 0.1 * HealthLimits{}.energy_growth);
    EXPECT_LT(overlap, HealthLimits{}.max_overlap_ratio);
  }
}

TEST(HealthCheck, TimeStepTwentyTimesTooLargeFiresAndNamesTheStep) {
  Simulation<2> sim = hammer_2d(20.0, 20.0);
  HealthMonitor<2> mon(sim);
  const auto g = run_monitored(sim, 4000, mon);
  ASSERT_TRUE(g);
  EXPECT_TRUE(g->kind == HealthProblem::energy_growth || g->kind == HealthProblem::overlap ||
              g->kind == HealthProblem::nan)
      << g->message();
  EXPECT_NE(g->likely_cause.find("time step too large"), std::string::npos) << g->message();
  EXPECT_GE(g->id, 500);
  std::printf("%s\n", g->message().c_str());
}

TEST(HealthCheck, InjectedNanVelocityIsFoundWithItsId) {
  Simulation<3> sim = pile_3d(1.0);
  sim.run(300);
  const std::size_t k = 137;
  sim.particles.v[k][1] = std::numeric_limits<double>::quiet_NaN();
  HealthMonitor<3> mon(sim);
  sim.step();  // the NaN reaches the position
  const auto g = mon.check(sim);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->kind, HealthProblem::nan);
  EXPECT_EQ(g->id, 1137);
  EXPECT_EQ(g->index, 137);
  EXPECT_NE(g->field.find("velocity"), std::string::npos) << g->field;
  EXPECT_NE(g->field.find("position"), std::string::npos) << g->field;
  EXPECT_EQ(g->step, 301);
  EXPECT_NE(g->message().find("particle id 1137"), std::string::npos) << g->message();
  std::printf("%s\n", g->message().c_str());
}

TEST(HealthCheck, LaunchedParticleLeavesTheDomain) {
  Simulation<3> sim = pile_3d(1.0);
  const std::size_t top = sim.particles.size() - 3;  // in the top layer, open above
  sim.particles.v[top] = Vec3{{0, 0, 5.0}};          // [m/s]
  HealthMonitor<3> mon(sim);
  // the box: the surfaces and walls at the start, grown by one largest extent on every side
  const double z_max = mon.reference().hi[2];
  EXPECT_GT(z_max, 2.0 * 8 * 2.2e-3);
  const auto g = run_monitored(sim, 4000, mon);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->kind, HealthProblem::left_domain) << g->message();
  EXPECT_EQ(g->id, 1000 + static_cast<std::int64_t>(top));
  EXPECT_GT(g->position[2], z_max);
  EXPECT_NEAR(g->box_hi[2], z_max, 1e-12);
  EXPECT_NE(g->likely_cause.find("open side"), std::string::npos) << g->message();
  // a free flight of that height takes (z_max - z0) / v: it was not caught before
  EXPECT_GT(g->time, (z_max - 0.02) / 5.0);
  std::printf("%s\n", g->message().c_str());
}

TEST(HealthCheck, UserBoxAndSwitchingOff) {
  Simulation<2> sim = hammer_2d(10.0, 1.0);
  HealthLimits tight;
  tight.domain_box = std::array<double, 6>{0.0, 0.0, 0.0, 1e-2, 1e-2, 0.0};  // [m]
  HealthReference<2> ref = make_health_reference(sim, tight);
  auto g = check_health(sim, tight, ref);
  ASSERT_TRUE(g);  // the die is 22 mm wide: the right part is outside
  EXPECT_EQ(g->kind, HealthProblem::left_domain);
  EXPECT_TRUE(g->position[0] > 1e-2 || g->position[1] > 1e-2) << g->message();
  tight.check_domain = false;
  ref = make_health_reference(sim, tight);
  EXPECT_FALSE(check_health(sim, tight, ref));
}

TEST(HealthCheck, DeepOverlapIsReportedWithBothIds) {
  Simulation<3> sim = pile_3d(1.0);
  // particles 0 and 1 are lattice neighbours 2.2 mm apart (listed: gap < skin); push 1
  // towards 0 until they overlap by ~0.6 of the smaller radius
  sim.particles.x[1][0] -= 0.8e-3;
  HealthMonitor<3> mon(sim);
  auto g = mon.check(sim);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->kind, HealthProblem::overlap);
  EXPECT_EQ(g->id, 1000);
  EXPECT_EQ(g->other_id, 1001);
  const auto& p = sim.particles;
  const double expected =
      (p.radius[0] + p.radius[1] - norm(p.x[1] - p.x[0])) / std::min(p.radius[0], p.radius[1]);
  EXPECT_NEAR(g->value, expected, 1e-12);
  EXPECT_GT(g->value, HealthLimits{}.max_overlap_ratio);
  EXPECT_NE(g->message().find("overlaps particle id 1001"), std::string::npos);
  // a wall overlap names the wall
  sim.particles.x[1][0] += 0.8e-3;
  sim.particles.x[0][2] = 0.4 * p.radius[0];  // 0.6 R into the floor
  g = mon.check(sim);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->kind, HealthProblem::overlap);
  EXPECT_EQ(g->id, 1000);
  EXPECT_EQ(g->wall_name, "floor");
  EXPECT_NEAR(g->value, 0.6, 1e-9);
}

TEST(HealthCheck, TooSoftContactForTheImpactSpeed) {
  // two spheres (E = 10 MPa) meet head-on at 10 m/s with a resolved step: the Hertz overlap
  // at that speed is ~0.7 R, beyond the default 0.5
  Simulation<3> sim;
  const int mat = sim.materials.add(validation::make_material("jelly", 1e7, 0.29, 7800, 0.9, 0.0));
  sim.materials.finalize(DampingModel::calibrated);
  const double r = 1e-3, m = 4.0 / 3.0 * std::numbers::pi * r * r * r * 7800;
  sim.particles.add(Vec3{{0, 0, 0}}, r, mat);
  sim.particles.add(Vec3{{2.1e-3, 0, 0}}, r, mat);
  sim.particles.id = {7, 8};
  sim.particles.v[0] = Vec3{{5.0, 0, 0}};
  sim.particles.v[1] = Vec3{{-5.0, 0, 0}};
  sim.params.dt = recommended_time_step(sim.materials[mat], r, 0.2, 10.0,
                                        sim.materials.pair(mat, mat).e_star, m);
  sim.params.skin = 0.5e-3;
  sim.setup();
  HealthMonitor<3> mon(sim);
  const auto g = run_monitored(sim, 3000, mon);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->kind, HealthProblem::overlap) << g->message();
  EXPECT_EQ(std::min(g->id, g->other_id), 7);
  EXPECT_EQ(std::max(g->id, g->other_id), 8);
  EXPECT_NE(g->likely_cause.find("contact too soft for the impact speed"), std::string::npos)
      << g->message();
  std::printf("%s\n", g->message().c_str());
}

}  // namespace
