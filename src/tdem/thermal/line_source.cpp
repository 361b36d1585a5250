#include "tdem/thermal/line_source.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace tdem {

double exponential_integral_e1(double x) {
  if (std::isnan(x) || x < 0.0) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0) return std::numeric_limits<double>::infinity();
  constexpr double kEps = 1e-16;
  if (x <= 1.0) {
    // E1(x) = -gamma - ln x - sum_{k>=1} (-x)^k / (k k!)
    double sum = 0.0, term = 1.0;
    for (int k = 1; k < 60; ++k) {
      term *= -x / k;  // (-x)^k / k!
      const double add = term / k;
      sum += add;
      if (std::abs(add) < kEps * std::abs(sum)) break;
    }
    return -std::numbers::egamma - std::log(x) - sum;
  }
  // E1(x) = e^-x / (x + 1 - 1^2 / (x + 3 - 2^2 / (x + 5 - ...))), modified Lentz
  constexpr double kTiny = 1e-300;
  double b = x + 1.0, c = 1.0 / kTiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 200; ++i) {
    const double a = -static_cast<double>(i) * i;
    b += 2.0;
    d = 1.0 / (a * d + b);
    c = b + a / c;
    const double delta = c * d;
    h *= delta;
    if (std::abs(delta - 1.0) < kEps) break;
  }
  return h * std::exp(-x);
}

double line_source_rise(double q, double k_e, double diffusivity, double r, double t) {
  return q / (4.0 * std::numbers::pi * k_e) *
         exponential_integral_e1(r * r / (4.0 * diffusivity * t));
}

double line_source_log_slope(double q, double k_e, double diffusivity, double r, double t) {
  return q / (4.0 * std::numbers::pi * k_e) * std::exp(-r * r / (4.0 * diffusivity * t));
}

}  // namespace tdem
