// Probes, time grids and the log-law fit.
#include <gtest/gtest.h>

#include <cmath>

#include "tdem/core/error.hpp"
#include "tdem/core/rng.hpp"
#include "tdem/sim/log_fit.hpp"
#include "tdem/sim/probe.hpp"

namespace {

using namespace tdem;

/// Three disks: two overlapping at the origin side, one far away; capacities 1, 3, 2 J/K.
ParticleStore<2> three_disks() {
  ParticleStore<2> p;
  p.add(Vec2{{0.0, 0.0}}, 1.0, 0, 300.0);
  p.add(Vec2{{1.5, 0.0}}, 1.0, 0, 400.0);
  p.add(Vec2{{10.0, 0.0}}, 1.0, 0, 500.0);
  p.heat_capacity = {1.0, 3.0, 2.0};
  return p;
}

TEST(Probe, PointInOverlappingDisksIsTheCapacityWeightedMean) {
  const ParticleStore<2> p = three_disks();
  const Probe pr = Probe::at_point("mid", p, Vec2{{0.75, 0.0}});
  EXPECT_EQ(pr.members().size(), 2u);
  EXPECT_DOUBLE_EQ(pr.heat_capacity(), 4.0);
  EXPECT_DOUBLE_EQ(pr.temperature(p.temperature), (300.0 + 3 * 400.0) / 4.0);
}

TEST(Probe, PointOutsideEveryDiskTakesTheNearest) {
  const ParticleStore<2> p = three_disks();
  const Probe pr = Probe::at_point("gap", p, Vec2{{7.0, 0.5}});  // 2.0 from disk 2's surface
  ASSERT_EQ(pr.members().size(), 1u);
  EXPECT_EQ(pr.members()[0], 2u);
  EXPECT_DOUBLE_EQ(pr.temperature(p.temperature), 500.0);
  EXPECT_THROW(Probe::at_point("none", ParticleStore<2>{}, Vec2{}), InputError);
}

TEST(Probe, BoxTakesTheCentresInside) {
  const ParticleStore<2> p = three_disks();
  const Probe pr = Probe::in_box("box", p, Vec2{{1.0, -1.0}}, Vec2{{11.0, 1.0}});
  EXPECT_EQ(pr.members(), (std::vector<std::uint32_t>{1, 2}));
  EXPECT_DOUBLE_EQ(pr.temperature(p.temperature), (3 * 400.0 + 2 * 500.0) / 5.0);
  EXPECT_THROW(Probe::in_box("empty", p, Vec2{{2.0, 2.0}}, Vec2{{3.0, 3.0}}), InputError);
}

TEST(Probe, SetSamplesSeriesAndRises) {
  ParticleStore<2> p = three_disks();
  ProbeSet set;
  set.add(Probe::at_point("a", p, Vec2{{0.0, 0.0}}));
  set.add(Probe::at_point("c", p, Vec2{{10.0, 0.0}}));
  set.sample(0.0, p.temperature);
  p.temperature[0] += 5.0;
  set.sample(2.0, p.temperature);
  EXPECT_EQ(set.times(), (std::vector<double>{0.0, 2.0}));
  EXPECT_EQ(set.series(0), (std::vector<double>{300.0, 305.0}));
  EXPECT_EQ(set.rise(0), (std::vector<double>{0.0, 5.0}));
  EXPECT_EQ(set.rise(1), (std::vector<double>{0.0, 0.0}));
}

TEST(Probe, LogAndLinearTimeGrids) {
  const std::vector<double> g = log_time_grid(1.0, 1000.0, 10.0);
  ASSERT_EQ(g.size(), 31u);
  EXPECT_EQ(g.front(), 1.0);
  EXPECT_EQ(g.back(), 1000.0);
  for (std::size_t k = 1; k < g.size(); ++k)
    EXPECT_NEAR(g[k] / g[k - 1], std::pow(10.0, 0.1), 1e-12);
  const std::vector<double> g2 = log_time_grid(2.0, 9.0, 1.0);  // 2, 9
  EXPECT_EQ(g2, (std::vector<double>{2.0, 9.0}));
  const std::vector<double> lin = linear_time_grid(0.0, 1.0, 0.3);
  ASSERT_EQ(lin.size(), 5u);
  EXPECT_DOUBLE_EQ(lin[3], 0.9);
  EXPECT_EQ(lin.back(), 1.0);
  EXPECT_THROW(log_time_grid(0.0, 1.0, 10.0), InputError);
  EXPECT_THROW(linear_time_grid(1.0, 0.5, 0.1), InputError);
}

TEST(LogFit, RecoversExactCoefficients) {
  const double a = 2.5, b = -7.0;
  const std::vector<double> t = log_time_grid(0.01, 1e4, 7.0);
  std::vector<double> rise;
  for (const double v : t) rise.push_back(a * std::log(v) + b);
  rise[0] = 1e6;  // outside the window: ignored
  const LogFit fit = fit_log_law(t, rise, 0.1, 1e3);
  EXPECT_NEAR(fit.slope, a, 1e-12);
  EXPECT_NEAR(fit.intercept, b, 1e-12);
  EXPECT_NEAR(fit.r_squared, 1.0, 1e-14);
  EXPECT_EQ(fit.points, 29u);  // 0.1 .. 1000, 7 per decade
}

TEST(LogFit, NoiseLowersRSquaredAndTooFewPointsGiveNaN) {
  Rng rng(3);
  const std::vector<double> t = log_time_grid(1.0, 1e3, 20.0);
  std::vector<double> rise;
  for (const double v : t) rise.push_back(std::log(v) + rng.uniform(-0.3, 0.3));
  const LogFit fit = fit_log_law(t, rise, 1.0, 1e3);
  EXPECT_NEAR(fit.slope, 1.0, 0.05);
  EXPECT_LT(fit.r_squared, 0.999);
  EXPECT_GT(fit.r_squared, 0.95);
  const LogFit none = fit_log_law(t, rise, 2e3, 3e3);
  EXPECT_EQ(none.points, 0u);
  EXPECT_TRUE(std::isnan(none.slope));
  const LogFit one = fit_log_law(t, rise, 1e3, 1e3);
  EXPECT_EQ(one.points, 1u);
  EXPECT_TRUE(std::isnan(one.r_squared));
}

TEST(LogFit, TimeToHalfRise) {
  // a ramp to 10 K over 10 s, then flat: half (5 K) at 5 s, interpolated between samples
  const std::vector<double> t = {0.0, 2.0, 4.0, 6.0, 10.0, 20.0};
  std::vector<double> rise;
  for (const double v : t) rise.push_back(std::min(v, 10.0));
  EXPECT_DOUBLE_EQ(time_to_half_rise(t, rise), 5.0);
  for (double& v : rise) v = -v;  // a fall works the same way
  EXPECT_DOUBLE_EQ(time_to_half_rise(t, rise), 5.0);
  // 1 - exp(-t/tau): tau ln 2 for the final value ~1
  std::vector<double> tt, rr;
  for (int k = 0; k <= 2000; ++k) {
    tt.push_back(0.01 * k);
    rr.push_back(1.0 - std::exp(-tt.back()));
  }
  EXPECT_NEAR(time_to_half_rise(tt, rr), -std::log(0.5 * (1.0 + std::exp(-20.0))), 1e-4);
  EXPECT_TRUE(std::isnan(time_to_half_rise({1.0, 2.0}, {0.0, 0.0})));
}

}  // namespace
