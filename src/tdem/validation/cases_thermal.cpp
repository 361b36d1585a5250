// Thermal verification cases (docs/MODEL.md §7.4–7.9, issue 3).
#include <cmath>
#include <numbers>
#include <string>

#include "tdem/core/rng.hpp"
#include "tdem/sim/time_step.hpp"
#include "tdem/validation/scenes.hpp"
#include "tdem/validation/validation.hpp"

namespace tdem::validation {
namespace {

double total_heat_content(const ParticleStore<3>& p) {
  double s = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) s += p.heat_capacity[i] * p.temperature[i];
  return s;
}

/// Two held particles in static contact with unequal radii, conductivities and heat
/// capacities; T1 - T2 decays as exp(-H (1/(m1 c1) + 1/(m2 c2)) t).
std::vector<Row> two_particle_conduction_case() {
  const std::string name = "two_particle_conduction";
  Simulation<3> sim;
  Material a = make_material("copper", 1.2e11, 0.34, 8900.0, 0.5, 0.3);
  a.conductivity = 390.0;
  a.specific_heat = 385.0;
  Material b = make_material("iron", 2.0e11, 0.29, 7800.0, 0.5, 0.3);
  b.conductivity = 80.0;
  b.specific_heat = 450.0;
  const int ma = sim.materials.add(a), mb = sim.materials.add(b);
  sim.materials.finalize(DampingModel::calibrated);
  const double r1 = 1e-3, r2 = 2e-3, overlap = 2e-6;
  sim.particles.add(Vec3{{0, 0, 0}}, r1, ma, 500.0);
  sim.particles.add(Vec3{{r1 + r2 - overlap, 0, 0}}, r2, mb, 300.0);
  for (auto& f : sim.particles.flags) f |= kFixedMotion;
  sim.params.dt = 1.0;
  sim.setup();
  const auto& p = sim.particles;
  const double r_eff = r1 * r2 / (r1 + r2);
  const double k_ij = 2.0 * a.conductivity * b.conductivity / (a.conductivity + b.conductivity);
  const double h = 2.0 * k_ij * std::sqrt(r_eff * overlap);
  const double rate = h * (1.0 / p.heat_capacity[0] + 1.0 / p.heat_capacity[1]);
  // explicit Euler multiplies the difference by (1 - rate dt) per step: with rate dt = 1e-4
  // the measured rate -ln(1 - rate dt)/dt differs from rate by 5e-5
  sim.params.dt = 1e-4 / rate;
  const double q0 = total_heat_content(p), diff0 = p.temperature[0] - p.temperature[1];
  const long steps = 30000;  // three e-foldings
  for (long s = 0; s < steps; ++s) sim.step();
  const double diff = p.temperature[0] - p.temperature[1];
  const double measured = -std::log(diff / diff0) / sim.time();
  return {
      compare(name, "decay rate of T1 - T2 [1/s]", rate, measured, 0.005),
      at_most(name, "relative change of sum m c T [-]", (total_heat_content(p) - q0) / q0, 1e-12)};
}

/// A chain of N = 20 held particles between two end particles at fixed temperature, all
/// bonds with conductance H: the decay rates of modes 1-3 are 4H/(mc) sin^2(n pi/(2(N+1))).
std::vector<Row> chain_modes_case() {
  const std::string name = "chain_modes";
  constexpr int kN = 20;
  Simulation<3> sim;
  const int mat = sim.materials.add(make_material("iron", 2e11, 0.29, 7800.0, 0.5, 0.3));
  sim.materials.finalize(DampingModel::calibrated);
  const double radius = 1e-3, overlap = 1e-6, spacing = 2.0 * radius - overlap;
  const double t_end = 300.0;
  auto mode = [&](int n, int i) { return std::sin(n * std::numbers::pi * i / (kN + 1)); };
  for (int i = 0; i <= kN + 1; ++i) {
    // initial profile: a mixture of the first three modes about the end temperature
    double t = t_end;
    if (i > 0 && i <= kN) t += 30.0 * mode(1, i) + 20.0 * mode(2, i) + 10.0 * mode(3, i);
    const std::size_t k = sim.particles.add(Vec3{{i * spacing, 0, 0}}, radius, mat, t);
    sim.particles.flags[k] |= kFixedMotion;
    if (i == 0 || i == kN + 1) sim.particles.flags[k] |= kFixedTemperature;
  }
  sim.params.dt = 1.0;
  sim.setup();
  const double h =
      2.0 * sim.materials.pair(mat, mat).conductivity * std::sqrt(0.5 * radius * overlap);
  const double mc = sim.particles.heat_capacity[1];
  auto rate = [&](int n) {
    const double s = std::sin(n * std::numbers::pi / (2.0 * (kN + 1)));
    return 4.0 * h / mc * s * s;
  };
  auto amplitude = [&](int n) {
    double a = 0.0;
    for (int i = 1; i <= kN; ++i) a += (sim.particles.temperature[i] - t_end) * mode(n, i);
    return a;
  };
  sim.params.dt = 1e-4 / rate(3);
  double a0[4];
  for (int n = 1; n <= 3; ++n) a0[n] = amplitude(n);
  const long steps = 20000;  // mode 3 decays by e^-2, mode 1 by ~e^-0.23
  for (long s = 0; s < steps; ++s) sim.step();
  std::vector<Row> rows;
  for (int n = 1; n <= 3; ++n) {
    const double measured = -std::log(amplitude(n) / a0[n]) / sim.time();
    rows.push_back(compare(name, "decay rate of mode " + std::to_string(n) + " [1/s]", rate(n),
                           measured, 0.01));
  }
  return rows;
}

/// A random dense packing of 2,000 held particles with random temperatures, conduction only,
/// 1e4 steps: total heat is constant to round-off.
std::vector<Row> adiabatic_conservation_case() {
  const std::string name = "adiabatic_conservation";
  Simulation<3> sim;
  const int mat = sim.materials.add(make_material("iron", 2e11, 0.29, 7800.0, 0.5, 0.3));
  sim.materials.finalize(DampingModel::calibrated);
  Rng rng(2024);
  const int n = 2000;
  const double r_mean = 1e-3;
  // solid fraction ~0.6 of overlapping random spheres: many contacts of many sizes
  const double side = std::cbrt(n * 4.0 / 3.0 * std::numbers::pi * std::pow(r_mean, 3) / 0.6);
  for (int i = 0; i < n; ++i) {
    Vec3 x{{rng.uniform(0, side), rng.uniform(0, side), rng.uniform(0, side)}};
    const std::size_t k =
        sim.particles.add(x, r_mean * rng.uniform(0.7, 1.3), mat, rng.uniform(250.0, 1000.0));
    sim.particles.flags[k] |= kFixedMotion;
  }
  sim.params.dt = 1.0;
  sim.setup();
  sim.params.dt = 0.5 * sim.thermal_step_limit();
  const double q0 = total_heat_content(sim.particles);
  for (long s = 0; s < 10000; ++s) sim.step();
  const double q1 = total_heat_content(sim.particles);
  return {at_most(name, "relative change of sum m c T [-]", (q1 - q0) / q0, 1e-12),
          at_least(name, "contacts in the packing [-]", 2.0 * n,
                   static_cast<double>(sim.stats().particle_contacts), 0.0)};
}

std::vector<Row> sliding_friction_heat_case() {
  const std::string name = "sliding_friction_heat";
  const SlidingResult r = run_sliding_sphere();
  const double expected = r.mass * r.v0 * r.v0 / 7.0;
  // equal materials share the heat equally; the tolerance is the round-off of a 1e-4 K rise
  // in a temperature of 300 K
  return {compare(name, "frictional heat, particle + wall [J]", expected,
                  r.heat_particle + r.heat_wall, 0.01),
          compare(name, "particle share of the heat (equal materials) [-]", 0.5,
                  r.heat_particle / (r.heat_particle + r.heat_wall), 1e-6)};
}

/// A free particle heated by dT grows by alpha R0 dT.
std::vector<Row> thermal_expansion_case() {
  const std::string name = "thermal_expansion";
  Simulation<3> sim;
  Material m = make_material("iron", 2e11, 0.29, 7800.0, 0.5, 0.3);
  m.expansion = 1.2e-5;
  const int mat = sim.materials.add(m);
  sim.materials.finalize(DampingModel::calibrated);
  const double r0 = 1e-3, t_ref = 300.0, d_t = 400.0;
  sim.particles.add(Vec3{{0, 0, 0}}, r0, mat, t_ref);
  sim.params.thermal_expansion = true;
  sim.params.reference_temperature = t_ref;
  sim.params.dt = 1e-7;
  sim.setup();
  // deliver m c dT of heat through the particle's heat account, in 100 portions
  for (int s = 0; s < 100; ++s) {
    sim.particles.heat_pending[0] += sim.particles.heat_capacity[0] * d_t / 100.0;
    sim.step();
  }
  const double grown = sim.particles.radius[0] - r0;
  return {compare(name, "temperature rise [K]", d_t, sim.particles.temperature[0] - t_ref, 1e-12),
          compare(name, "radius growth [m]", m.expansion * r0 * d_t, grown, 1e-12)};
}

/// 500 particles fall onto a bed with friction and damping heat on: the ledger closes.
std::vector<Row> ledger_closure_impact_case() {
  const std::string name = "ledger_closure_impact";
  Simulation<3> sim;
  const int mat = sim.materials.add(make_material("soft_iron", 1e8, 0.29, 7800.0, 0.5, 0.5));
  sim.materials.finalize(DampingModel::calibrated);
  sim.params.damping_heat = true;
  sim.params.frictional_heat = true;
  sim.params.gravity = Vec3{{0, 0, -9.81}};
  const double r = 1e-3, side = 0.016;
  add_box_walls(sim, Vec3{{0, 0, 0}}, Vec3{{side, side, 0.2}}, mat);
  // the bed: a held square layer on the floor
  for (double x = r; x < side - r * 0.99; x += 2 * r)
    for (double y = r; y < side - r * 0.99; y += 2 * r) {
      const std::size_t k = sim.particles.add(Vec3{{x, y, r}}, r, mat);
      sim.particles.flags[k] |= kFixedMotion;
    }
  Rng rng(7);
  int placed = 0;
  while (placed < 500) {
    Vec3 x{{rng.uniform(r, side - r), rng.uniform(r, side - r), rng.uniform(6 * r, 40 * r)}};
    const double ri = r * rng.uniform(0.8, 1.2);
    bool free = true;
    for (std::size_t j = 0; j < sim.particles.size() && free; ++j) {
      const double s = sim.particles.radius[j] + ri;
      free = norm2(sim.particles.x[j] - x) > s * s;
    }
    if (!free) continue;
    sim.particles.add(x, ri, mat);
    ++placed;
  }
  // the engine's step rule, with the impact speed of a fall from the top of the cloud
  const double r_min = 0.8 * r, m_min = 4.0 / 3.0 * std::numbers::pi * std::pow(r_min, 3) * 7800;
  sim.params.dt =
      recommended_time_step(sim.materials[mat], r_min, 0.2, std::sqrt(2 * 9.81 * 40 * r),
                            sim.materials.pair(mat, mat).e_star, m_min);
  sim.setup();
  const double e0 = sim.initial_energy();
  while (sim.time() < 0.25) sim.step();
  return {
      at_most(name, "ledger closure error / initial energy [-]", sim.closure_error() / e0, 1e-3)};
}

}  // namespace

void register_thermal_cases(std::vector<Case>& cases) {
  cases.push_back({"two_particle_conduction", "two held particles exchange heat",
                   two_particle_conduction_case});
  cases.push_back(
      {"chain_modes", "decay rates of a conducting chain's first three modes", chain_modes_case});
  cases.push_back({"adiabatic_conservation", "conduction in a random packing conserves heat",
                   adiabatic_conservation_case});
  cases.push_back({"sliding_friction_heat", "sliding-to-rolling converts m v0^2 / 7 into heat",
                   sliding_friction_heat_case});
  cases.push_back(
      {"thermal_expansion", "a heated free particle grows by alpha R0 dT", thermal_expansion_case});
  cases.push_back({"ledger_closure_impact", "particles falling onto a bed: the ledger closes",
                   ledger_closure_impact_case});
}

}  // namespace tdem::validation
