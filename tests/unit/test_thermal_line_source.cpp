// E1 against tabulated values, and the line-source helpers built on it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tdem/thermal/line_source.hpp"

namespace {

using tdem::exponential_integral_e1;

TEST(ThermalE1, KnownValues) {
  // mpmath.e1 to 15 digits (the first three as quoted in the issue)
  struct Case {
    double x, e1;
  };
  const Case cases[] = {
      {1.0, 0.219383934395520},     {0.1, 1.82292395841939},  {5.0, 0.00114829559127533},
      {0.001, 6.33153936413615},    {0.5, 0.559773594776161}, {2.0, 0.0489005107080611},
      {10.0, 4.15696892968532e-06}, {1e-8, 17.8434650890508}, {30.0, 3.02155201068881e-15}};
  for (const Case& c : cases) EXPECT_NEAR(exponential_integral_e1(c.x) / c.e1, 1.0, 1e-13) << c.x;
}

TEST(ThermalE1, SeriesAndContinuedFractionMeetAtOne) {
  const double below = exponential_integral_e1(1.0 - 1e-12);
  const double above = exponential_integral_e1(1.0 + 1e-12);
  // dE1/dx = -e^-x / x = -0.3679 at 1
  EXPECT_NEAR((above - below) / 2e-12, -std::exp(-1.0), 1e-3);
}

TEST(ThermalE1, EdgesAndSmallArgumentAsymptote) {
  EXPECT_TRUE(std::isinf(exponential_integral_e1(0.0)));
  EXPECT_TRUE(std::isnan(exponential_integral_e1(-1.0)));
  // E1(x) = -gamma - ln x + x + O(x^2)
  const double x = 1e-6;
  EXPECT_NEAR(exponential_integral_e1(x), -std::numbers::egamma - std::log(x) + x, 1e-12);
}

TEST(ThermalE1, LineSourceRiseAndSlope) {
  const double q = 2.0, k = 3.0, d = 1e-5, r = 1e-3, t = 10.0;
  const double x = r * r / (4 * d * t);
  const double pre = q / (4 * std::numbers::pi * k);
  EXPECT_DOUBLE_EQ(tdem::line_source_rise(q, k, d, r, t), pre * exponential_integral_e1(x));
  // the slope is the derivative with respect to ln t
  const double h = 1e-5;
  const double numeric = (tdem::line_source_rise(q, k, d, r, t * std::exp(h)) -
                          tdem::line_source_rise(q, k, d, r, t * std::exp(-h))) /
                         (2 * h);
  EXPECT_NEAR(numeric / tdem::line_source_log_slope(q, k, d, r, t), 1.0, 1e-8);
}

}  // namespace
