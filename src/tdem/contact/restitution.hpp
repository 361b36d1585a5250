#pragma once
// Mapping between the restitution coefficient e and the damping parameter beta of the
// Hertz + viscous contact (docs/MODEL.md §3).

namespace tdem {

/// beta = ln e / sqrt(ln^2 e + pi^2) (the linear-spring relation used by LIGGGHTS).
double beta_linear_formula(double restitution);

/// Restitution that a Hertz collision with damping parameter beta actually returns.
/// With gamma_n ∝ delta^(1/4) the answer does not depend on speed, mass or stiffness: it
/// is found by integrating the dimensionless equation x'' = -x^1.5 - sqrt(5) b x^0.25 x'.
double restitution_of_beta(double beta);

/// The beta for which a Hertz collision returns the given restitution (bisection on
/// restitution_of_beta, to 1e-10 in e).
double beta_calibrated(double restitution);

}  // namespace tdem
