// Radius distributions: moments of the draws against the analytic ones, truncation, and
// reproducibility for a seed.
#include <gtest/gtest.h>

#include <cmath>

#include "tdem/core/radius_distribution.hpp"

namespace {

using tdem::RadiusDistribution;
using tdem::RadiusDistributionKind;

struct Moments {
  double mean = 0.0, sd = 0.0, lo = 1e300, hi = -1e300;
};

Moments draw(const RadiusDistribution& d, int n, bool log_space = false) {
  tdem::Rng rng(42);
  double s = 0.0, s2 = 0.0;
  Moments m;
  for (int k = 0; k < n; ++k) {
    const double r = d.sample(rng);
    const double x = log_space ? std::log(r) : r;
    s += x;
    s2 += x * x;
    m.lo = std::min(m.lo, r);
    m.hi = std::max(m.hi, r);
  }
  m.mean = s / n;
  m.sd = std::sqrt(s2 / n - m.mean * m.mean);
  return m;
}

// With 2e5 draws the standard error of the mean is sd / 447: tolerances are ~5 of those.
TEST(RadiusDistribution, UniformHasItsMeanAndSpread) {
  const RadiusDistribution d{RadiusDistributionKind::uniform, 1e-3, 2e-3, 0, 0};
  const Moments m = draw(d, 200000);
  EXPECT_NEAR(m.mean, 1.5e-3, 5 * (1e-3 / std::sqrt(12.0)) / 447);
  EXPECT_NEAR(m.sd, 1e-3 / std::sqrt(12.0), 0.01 * 1e-3 / std::sqrt(12.0));
  EXPECT_GE(m.lo, 1e-3);
  EXPECT_LE(m.hi, 2e-3);
}

TEST(RadiusDistribution, NormalWithWideWindowHasItsMoments) {
  const RadiusDistribution d{RadiusDistributionKind::normal, 0.1e-3, 10e-3, 1e-3, 0.1e-3};
  const Moments m = draw(d, 200000);
  EXPECT_NEAR(m.mean, 1e-3, 5 * 0.1e-3 / 447);
  EXPECT_NEAR(m.sd, 0.1e-3, 0.01 * 0.1e-3);
}

TEST(RadiusDistribution, LognormalHasItsLogMoments) {
  const RadiusDistribution d{RadiusDistributionKind::lognormal, 1e-6, 1.0, 1e-3, 0.3};
  const Moments m = draw(d, 200000, true);
  EXPECT_NEAR(m.mean, std::log(1e-3), 5 * 0.3 / 447);
  EXPECT_NEAR(m.sd, 0.3, 0.01 * 0.3);
}

TEST(RadiusDistribution, TruncationIsRespectedAndDrawsRepeat) {
  const RadiusDistribution d{RadiusDistributionKind::lognormal, 0.8e-3, 1.2e-3, 1e-3, 0.5};
  const Moments m = draw(d, 20000);
  EXPECT_GE(m.lo, 0.8e-3);
  EXPECT_LE(m.hi, 1.2e-3);
  tdem::Rng a(7), b(7);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(d.sample(a), d.sample(b));
}

}  // namespace
