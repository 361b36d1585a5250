#include "tdem/sim/log_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tdem {

LogFit fit_log_law(const std::vector<double>& t, const std::vector<double>& rise, double t0,
                   double t1) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  LogFit fit{kNaN, kNaN, kNaN, 0};
  double sx = 0.0, sy = 0.0;
  const std::size_t n = std::min(t.size(), rise.size());
  for (std::size_t k = 0; k < n; ++k)
    if (t[k] >= t0 && t[k] <= t1 && t[k] > 0.0) {
      sx += std::log(t[k]);
      sy += rise[k];
      ++fit.points;
    }
  if (fit.points < 2) return fit;
  const double mx = sx / fit.points, my = sy / fit.points;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;  // centred sums
  for (std::size_t k = 0; k < n; ++k)
    if (t[k] >= t0 && t[k] <= t1 && t[k] > 0.0) {
      const double dx = std::log(t[k]) - mx, dy = rise[k] - my;
      sxx += dx * dx;
      sxy += dx * dy;
      syy += dy * dy;
    }
  if (!(sxx > 0.0)) return fit;
  fit.slope = sxy / sxx;
  fit.intercept = my - fit.slope * mx;
  // R^2 = 1 - SS_res / SS_tot, with SS_res = syy - A sxy for a least-squares line
  fit.r_squared = syy > 0.0 ? 1.0 - std::max(0.0, syy - fit.slope * sxy) / syy : 1.0;
  return fit;
}

double time_to_half_rise(const std::vector<double>& t, const std::vector<double>& rise) {
  const std::size_t n = std::min(t.size(), rise.size());
  if (n == 0 || rise[n - 1] == 0.0) return std::numeric_limits<double>::quiet_NaN();
  const double sign = rise[n - 1] > 0.0 ? 1.0 : -1.0;
  const double half = 0.5 * sign * rise[n - 1];
  if (sign * rise[0] >= half) return t[0];
  for (std::size_t k = 1; k < n; ++k) {
    const double a = sign * rise[k - 1], b = sign * rise[k];
    if (b >= half) return t[k - 1] + (half - a) / (b - a) * (t[k] - t[k - 1]);
  }
  return t[n - 1];
}

}  // namespace tdem
