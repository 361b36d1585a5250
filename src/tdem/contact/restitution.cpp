#include "tdem/contact/restitution.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>

namespace tdem {

double beta_linear_formula(double restitution) {
  if (restitution >= 1.0) return 0.0;
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

namespace {
// Dimensionless normal force of the damped Hertz contact, clamped at zero (no attraction).
double accel(double x, double v, double b) {
  if (x <= 0.0) return 0.0;
  const double f = -std::pow(x, 1.5) - std::sqrt(5.0) * b * std::pow(x, 0.25) * v;
  return std::min(f, 0.0);
}
}  // namespace

double restitution_of_beta(double beta) {
  const double b = -beta;
  if (b <= 0.0) return 1.0;
  // RK4 on (x, v) from first touch x = 0, v = 1 (approach speed scaled to one). The
  // collision lasts about 3.2 time units; 1e-4 resolves e to ~1e-9.
  double x = 0.0, v = 1.0;
  const double h = 1e-4;
  for (int step = 0; step < 10000000; ++step) {
    const double k1x = v, k1v = accel(x, v, b);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v, b);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v, b);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v, b);
    x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    // the contact ends when the bodies separate or the clamped force vanishes while receding
    if (x <= 0.0 || (v < 0.0 && accel(x, v, b) >= 0.0)) return -v;
  }
  return 0.0;  // fully damped (does not happen for finite b)
}

double beta_calibrated(double restitution) {
  if (restitution >= 1.0) return 0.0;
  static std::mutex mutex;
  static std::map<double, double> cache;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = cache.find(restitution); it != cache.end()) return it->second;
  // restitution_of_beta decreases monotonically as beta goes from 0 to -1.
  double lo = -10.0, hi = 0.0;  // e(lo) ~ 0 (overdamped), e(hi) = 1
  for (int it = 0; it < 60 && hi - lo > 1e-12; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (restitution_of_beta(mid) > restitution)
      hi = mid;
    else
      lo = mid;
  }
  const double beta = 0.5 * (lo + hi);
  cache[restitution] = beta;
  return beta;
}

}  // namespace tdem
