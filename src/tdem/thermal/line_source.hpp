#pragma once
// The exponential integral E1 and the continuum line-source solution of docs/MODEL.md §1, the
// analytic answer of the lattice verification case (docs/MODEL.md §7.7).

namespace tdem {

/// E1(x) = int_x^inf e^-u / u du for x > 0 [-]: the power series for x <= 1, the continued
/// fraction (modified Lentz) above; relative accuracy ~1e-15. +inf at 0, NaN for x < 0.
double exponential_integral_e1(double x);

/// Temperature rise of an infinite 2D medium around a constant line source:
/// dT = q / (4 pi k_e) E1(r^2 / (4 D t)) [K].
/// q: source strength [W] (2D: per unit depth, k_e then in W/K), k_e: effective
/// conductivity [W/(m K)] or [W/K] in 2D, diffusivity [m^2/s], r: distance [m], t: time [s].
double line_source_rise(double q, double k_e, double diffusivity, double r, double t);

/// Slope d(dT)/d(ln t) of the line-source rise: q / (4 pi k_e) exp(-r^2 / (4 D t)) [K].
double line_source_log_slope(double q, double k_e, double diffusivity, double r, double t);

}  // namespace tdem
