// Mechanical verification cases (docs/MODEL.md §7.1–7.4).
#include <cmath>
#include <numbers>
#include <string>

#include "tdem/sim/time_step.hpp"
#include "tdem/validation/scenes.hpp"
#include "tdem/validation/validation.hpp"

namespace tdem::validation {
namespace {

/// Outcome of a head-on binary collision.
struct BinaryImpact {
  double contact_time = 0.0;    ///< measured contact duration [s]
  double predicted_time = 0.0;  ///< 2.87 (m*^2 / (R* E*^2 v0))^(1/5) [s]
  double restitution = 0.0;     ///< separation speed / approach speed [-]
};

/// Two unequal particles approach head-on at relative speed v0 = 1 m/s. The step resolves
/// the collision with ~2000 steps; touch and release times are interpolated linearly.
template <int D>
BinaryImpact binary_impact(double restitution) {
  Simulation<D> sim;
  const int mat = sim.materials.add(make_material("al", 7e10, 0.3, 2700.0, restitution, 0.3));
  sim.materials.finalize(DampingModel::calibrated);
  sim.params.thermal = false;
  if constexpr (D == 2) {
    sim.params.mass_model = MassModel2D::cylinder;  // m = pi R^2 t rho
    sim.params.thickness = 1e-3;
  }
  const double r1 = 1e-3, r2 = 1.5e-3, v0 = 1.0, gap = 1e-5;
  Vec<D> x1{}, x2{};
  x2[0] = r1 + r2 + gap;
  sim.particles.add(x1, r1, mat);
  sim.particles.add(x2, r2, mat);
  sim.particles.v[0][0] = 0.5 * v0;
  sim.particles.v[1][0] = -0.5 * v0;
  sim.params.dt = 1.0;  // replaced below once the masses are known
  sim.setup();
  const double m1 = sim.particles.mass[0], m2 = sim.particles.mass[1];
  const double m_eff = m1 * m2 / (m1 + m2), r_eff = r1 * r2 / (r1 + r2);
  BinaryImpact out;
  out.predicted_time = hertz_collision_time(m_eff, r_eff, sim.materials.pair(mat, mat).e_star, v0);
  sim.params.dt = out.predicted_time / 2000.0;

  auto gap_now = [&] { return sim.particles.x[1][0] - sim.particles.x[0][0] - (r1 + r2); };
  double g_prev = gap_now(), t_prev = sim.time();
  double t_touch = -1.0, t_release = -1.0;
  const long max_steps = 100000;
  for (long s = 0; s < max_steps && t_release < 0.0; ++s) {
    sim.step();
    const double g = gap_now(), t = sim.time();
    if (t_touch < 0.0 && g_prev > 0.0 && g <= 0.0)
      t_touch = t_prev + (t - t_prev) * g_prev / (g_prev - g);
    if (t_touch >= 0.0 && g_prev <= 0.0 && g > 0.0)
      t_release = t_prev + (t - t_prev) * (-g_prev) / (g - g_prev);
    g_prev = g;
    t_prev = t;
  }
  // A damped contact may release its force before the surfaces part: measure the speed once
  // the gap is open again, when no force acts.
  out.contact_time = t_release - t_touch;
  out.restitution = (sim.particles.v[1][0] - sim.particles.v[0][0]) / v0;
  return out;
}

template <int D>
std::vector<Row> hertz_contact_time_case(const std::string& name) {
  const BinaryImpact r = binary_impact<D>(1.0);
  return {compare(name, "contact duration [s]", r.predicted_time, r.contact_time, 0.01)};
}

template <int D>
std::vector<Row> restitution_case(const std::string& name) {
  std::vector<Row> rows;
  for (double e : {0.3, 0.6, 0.9}) {
    const BinaryImpact r = binary_impact<D>(e);
    char q[64];
    std::snprintf(q, sizeof q, "restitution for e = %.1f [-]", e);
    rows.push_back(compare(name, q, e, r.restitution, 0.01));
  }
  return rows;
}

std::vector<Row> sliding_to_rolling_case() {
  const std::string name = "sliding_to_rolling_3d";
  const SlidingResult r = run_sliding_sphere();
  return {compare(name, "final speed [m/s]", 5.0 / 7.0 * r.v0, r.v_final, 0.005),
          compare(name, "final omega R [m/s]", 5.0 / 7.0 * r.v0, r.spin_speed, 0.005)};
}

/// Energy error of the elastic gas over `steps` steps of dt = fraction * T_R, sampled every
/// 50 steps: the largest and the root-mean-square |E(t) - E0| / E0.
struct GasDrift {
  double max = 0.0, rms = 0.0;
};

template <int D>
GasDrift gas_energy_drift(double dt_fraction, long steps) {
  Simulation<D> sim = make_elastic_gas<D>(1000, 0.1, 12345);
  sim.params.dt = dt_fraction * rayleigh_time(sim.materials[0], 1e-3);
  sim.setup();
  const double e0 = sim.initial_energy();
  GasDrift drift;
  double sum2 = 0.0;
  long samples = 0;
  for (long s = 0; s < steps; ++s) {
    sim.step();
    if (s % 50 == 49) {
      const double d = std::abs(sim.ledger().total() - e0) / e0;
      drift.max = std::max(drift.max, d);
      sum2 += d * d;
      ++samples;
    }
  }
  drift.rms = std::sqrt(sum2 / static_cast<double>(samples));
  return drift;
}

template <int D>
std::vector<Row> energy_conservation_case(const std::string& name) {
  // The same physical time at each step: 1e5 steps at 0.2 T_R, 2e5 at 0.1, 4e5 at 0.05.
  // The bound is checked on the largest error; the order of convergence on the RMS error
  // over the 2,000 samples (the largest is an extreme value of a few fast collisions, and
  // the trajectories at different steps part ways after a few collisions).
  const GasDrift d1 = gas_energy_drift<D>(0.2, 100000);
  const GasDrift d2 = gas_energy_drift<D>(0.1, 200000);
  const GasDrift d3 = gas_energy_drift<D>(0.05, 400000);
  return {
      at_most(name, "max relative energy error at dt = 0.2 T_R [-]", d1.max, 2e-3),
      at_least(name, "RMS error ratio dt = 0.2 / 0.1 T_R [-] (>= 3)", 4.0, d1.rms / d2.rms, 0.25),
      at_least(name, "RMS error ratio dt = 0.1 / 0.05 T_R [-] (>= 3)", 4.0, d2.rms / d3.rms, 0.25)};
}

/// Rebound of a sphere hitting a wall at `angle_deg` from the normal (Chung & Ooi 2011,
/// test 4: alumina sphere, 3.9 m/s, mu = 0.092, elastic).
struct ObliqueRebound {
  double v_n = 0.0, v_t = 0.0;  ///< incident normal and tangential speeds [m/s]
  double v_t_out = 0.0;         ///< rebound tangential centre speed [m/s]
  double spin_out = 0.0;        ///< rebound spin [rad/s]
  double v_cp_out = 0.0;        ///< rebound tangential speed of the contact point [m/s]
};
constexpr double kObliqueRadius = 2.55e-3, kObliqueMu = 0.092, kObliqueE = 1.0;

ObliqueRebound oblique_impact(double angle_deg) {
  Simulation<3> sim;
  const int mat =
      sim.materials.add(make_material("alumina", 3.8e11, 0.23, 4000.0, kObliqueE, kObliqueMu));
  sim.materials.finalize(DampingModel::calibrated);
  sim.params.thermal = false;
  Wall<3> floor;
  floor.point = Vec3{{0, 0, 0}};
  floor.normal = Vec3{{0, 0, 1}};
  floor.material = mat;
  sim.walls.push_back(floor);
  const double v = 3.9, theta = angle_deg * std::numbers::pi / 180.0, R = kObliqueRadius;
  ObliqueRebound r;
  r.v_n = v * std::cos(theta);
  r.v_t = v * std::sin(theta);
  sim.particles.add(Vec3{{0, 0, R + 1e-6}}, R, mat);
  sim.particles.v[0] = Vec3{{r.v_t, 0, -r.v_n}};
  sim.params.dt = 1.0;
  sim.setup();
  const double m = sim.particles.mass[0];
  sim.params.dt = hertz_collision_time(m, R, sim.materials.pair(mat, mat).e_star, r.v_n) / 2000.0;
  bool touched = false;
  for (long s = 0; s < 200000; ++s) {
    sim.step();
    const double z = sim.particles.x[0][2];
    touched = touched || z < R;
    if (touched && z > R) break;
  }
  r.v_t_out = sim.particles.v[0][0];
  r.spin_out = sim.particles.w[0][1];
  r.v_cp_out = r.v_t_out - R * r.spin_out;
  return r;
}

std::vector<Row> oblique_impact_case() {
  const std::string name = "oblique_impact_3d";
  std::vector<Row> rows;
  const double mu = kObliqueMu, e = kObliqueE, R = kObliqueRadius;
  // gross sliding: tan(theta) >= 7 mu (1 + e), twice the threshold 7/2 mu (1 + e)
  const double theta_min = std::atan(7.0 * mu * (1.0 + e)) * 180.0 / std::numbers::pi;
  for (double angle : {std::ceil(theta_min), 65.0, 80.0}) {
    const ObliqueRebound r = oblique_impact(angle);
    char q[96];
    std::snprintf(q, sizeof q, "rebound tangential speed at %.0f deg [m/s]", angle);
    rows.push_back(compare(name, q, r.v_t - mu * (1.0 + e) * r.v_n, r.v_t_out, 0.01));
    std::snprintf(q, sizeof q, "rebound spin at %.0f deg [rad/s]", angle);
    rows.push_back(compare(name, q, 2.5 * mu * (1.0 + e) * r.v_n / R, r.spin_out, 0.01));
  }
  // micro-slip: at small incidence (normalised angle 2 tan(theta) / (mu (1 + e)) between
  // about 2 and 6, below gross sliding at 7) the contact point's tangential velocity reverses
  for (double angle : {14.0, 18.0, 22.0}) {
    const ObliqueRebound r = oblique_impact(angle);
    char q[96];
    std::snprintf(q, sizeof q, "contact-point speed ratio out/in at %.0f deg [-] (< 0)", angle);
    rows.push_back(negative(name, q, r.v_cp_out / r.v_t));
  }
  return rows;
}

}  // namespace

void register_mechanics_cases(std::vector<Case>& cases) {
  cases.push_back({"hertz_contact_time_3d", "binary Hertz impact, e = 1: contact duration",
                   [] { return hertz_contact_time_case<3>("hertz_contact_time_3d"); }});
  cases.push_back({"hertz_contact_time_2d", "binary Hertz impact of disks, e = 1",
                   [] { return hertz_contact_time_case<2>("hertz_contact_time_2d"); }});
  cases.push_back({"restitution_3d", "restitution recovered for e = 0.3, 0.6, 0.9",
                   [] { return restitution_case<3>("restitution_3d"); }});
  cases.push_back({"restitution_2d", "restitution of disks for e = 0.3, 0.6, 0.9",
                   [] { return restitution_case<2>("restitution_2d"); }});
  cases.push_back(
      {"sliding_to_rolling_3d", "sliding sphere ends rolling at 5/7 v0", sliding_to_rolling_case});
  cases.push_back({"energy_conservation_3d", "elastic gas: energy drift, second order in dt",
                   [] { return energy_conservation_case<3>("energy_conservation_3d"); }});
  cases.push_back({"energy_conservation_2d", "elastic gas of disks: energy drift",
                   [] { return energy_conservation_case<2>("energy_conservation_2d"); }});
  cases.push_back({"oblique_impact_3d", "oblique impact on a wall (Chung & Ooi 2011, test 4)",
                   oblique_impact_case});
}

}  // namespace tdem::validation
