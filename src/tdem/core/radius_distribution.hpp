#pragma once
// Particle-size distributions for fill generators: uniform, normal and log-normal radii,
// truncated to [r_min, r_max] by rejection, drawn from the seeded Rng (reproducible).
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "tdem/core/rng.hpp"

namespace tdem {

enum class RadiusDistributionKind { uniform, normal, lognormal };

struct RadiusDistribution {
  RadiusDistributionKind kind = RadiusDistributionKind::uniform;
  double r_min = 0.0;   ///< smallest radius drawn [m]
  double r_max = 0.0;   ///< largest radius drawn [m]
  double mean = 0.0;    ///< normal: mean radius [m]; lognormal: median radius [m]
  double sigma = 0.0;   ///< normal: standard deviation [m]; lognormal: sd of ln R [-]

  /// One radius [m]. Normal and log-normal draws outside [r_min, r_max] are redrawn (at most
  /// 10^6 times; a window that holds almost none of the distribution throws).
  double sample(Rng& rng) const {
    if (kind == RadiusDistributionKind::uniform || r_max <= r_min) return rng.uniform(r_min, r_max);
    for (int attempt = 0; attempt < 1000000; ++attempt) {
      const double z = standard_normal(rng);
      const double r = kind == RadiusDistributionKind::normal ? mean + sigma * z
                                                              : mean * std::exp(sigma * z);
      if (r >= r_min && r <= r_max) return r;
    }
    throw std::runtime_error("radius distribution: [r_min, r_max] holds almost no probability");
  }

  /// A standard normal deviate (Box-Muller, one of the pair).
  static double standard_normal(Rng& rng) {
    double u1 = rng.uniform();
    while (u1 <= 0.0) u1 = rng.uniform();
    const double u2 = rng.uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
};

}  // namespace tdem
