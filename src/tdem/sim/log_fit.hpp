#pragma once
// The log law of docs/MODEL.md §1/§6: least-squares fit dT = A ln t + B over a time window, and
// the time a probe takes to reach half its final rise.
#include <cstddef>
#include <vector>

namespace tdem {

struct LogFit {
  double slope = 0.0;      ///< A [K] (per unit of ln t)
  double intercept = 0.0;  ///< B [K] (t in seconds)
  double r_squared = 0.0;  ///< coefficient of determination [-]
  std::size_t points = 0;  ///< samples inside the window
};

/// Fits dT = A ln t + B to the samples (t [s], dT [K]) with t0 <= t <= t1 and t > 0. With
/// fewer than two distinct times in the window, A, B and R^2 are NaN.
LogFit fit_log_law(const std::vector<double>& t, const std::vector<double>& rise, double t0,
                   double t1);

/// First time the rise reaches half its final value rise.back(), interpolated linearly
/// between samples [s]; NaN when the final rise is 0 or there are no samples. Works for a
/// falling "rise" (a negative final value) too.
double time_to_half_rise(const std::vector<double>& t, const std::vector<double>& rise);

}  // namespace tdem
