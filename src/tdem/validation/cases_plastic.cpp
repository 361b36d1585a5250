// Verification cases of the hysteretic contact law (docs/MODEL.md §3b, §7.12): the
// Walton–Braun restitution e = sqrt(k1/k2) at every speed, between two spheres and against a
// wall, and the plastic work of a normal impact, booked as heat in the ledger.
#include <cmath>
#include <cstdio>
#include <string>

#include "tdem/contact/contact_laws.hpp"
#include "tdem/validation/scenes.hpp"
#include "tdem/validation/validation.hpp"

namespace tdem::validation {
namespace {

constexpr double kLoadingStiffness = 1e5;  ///< k1 [N/m]

/// A frictionless steel-like material on the hysteretic law with k1 = kLoadingStiffness
/// and k2 = k1 / ratio.
Material hysteretic_material(double ratio) {
  Material m = make_material("wb", 2e11, 0.3, 7800.0, 0.5, 0.0);
  m.contact_law = *find_law(HookeHysteresisLaw::kName);
  m.law_values[HookeHysteresisLaw::kK1] = kLoadingStiffness;
  m.law_values[HookeHysteresisLaw::kK2] = kLoadingStiffness / ratio;
  return m;
}

/// Outcome of a normal impact on the hysteretic law.
struct HystereticImpact {
  double restitution = 0.0;    ///< separation speed / approach speed [-]
  double impact_energy = 0.0;  ///< 1/2 m* v0^2 [J]
  double plastic_work = 0.0;   ///< booked: plastic heat + cold work [J]
  double heat = 0.0;           ///< in the particles (and the wall) [J]
  double closure = 0.0;        ///< the ledger's closure error [J]
};

/// Two unequal spheres (radii 1 and 1.5 mm) approaching head-on at relative speed v0
/// (wall: one sphere of radius 1 mm onto a fixed plane), k1/k2 = ratio, with
/// `steps_per_period` steps per 2 pi sqrt(m*/k1). Runs until the bodies are apart again.
HystereticImpact hysteretic_impact(double ratio, double v0, bool wall, double steps_per_period) {
  Simulation<3> sim;
  const int mat = sim.materials.add(hysteretic_material(ratio));
  sim.materials.finalize(DampingModel::calibrated);
  sim.params.thermal = true;  // the plastic work becomes heat in the particles
  const double r1 = 1e-3, r2 = 1.5e-3, gap = 1e-6;
  if (wall) {
    Wall<3> floor;
    floor.point = Vec3{{0, 0, 0}};
    floor.normal = Vec3{{1, 0, 0}};
    floor.material = mat;
    floor.name = "floor";
    sim.walls.push_back(floor);
    sim.particles.add(Vec3{{r1 + gap, 0, 0}}, r1, mat);
    sim.particles.v[0][0] = -v0;
  } else {
    sim.particles.add(Vec3{{0, 0, 0}}, r1, mat);
    sim.particles.add(Vec3{{r1 + r2 + gap, 0, 0}}, r2, mat);
    sim.particles.v[0][0] = 0.5 * v0;
    sim.particles.v[1][0] = -0.5 * v0;
  }
  sim.params.dt = 1.0;  // replaced once the masses are known
  sim.setup();
  const double m1 = sim.particles.mass[0];
  const double m_eff = wall ? m1 : m1 * sim.particles.mass[1] / (m1 + sim.particles.mass[1]);
  sim.params.dt = 2.0 * std::acos(-1.0) * std::sqrt(m_eff / kLoadingStiffness) / steps_per_period;
  sim.reset_ledger_reference();
  auto gap_now = [&] {
    return wall ? sim.particles.x[0][0] - r1
                : sim.particles.x[1][0] - sim.particles.x[0][0] - (r1 + r2);
  };
  bool touched = false;
  for (long s = 0; s < 10'000'000; ++s) {
    sim.step();
    const double g = gap_now();
    if (g <= 0.0) touched = true;
    if (touched && g > 0.0) break;
  }
  HystereticImpact out;
  const double v_sep = wall ? sim.particles.v[0][0] : sim.particles.v[1][0] - sim.particles.v[0][0];
  out.restitution = v_sep / v0;
  out.impact_energy = 0.5 * m_eff * v0 * v0;
  const EnergyLedger e = sim.ledger();
  out.plastic_work = e.plastic_heat + e.cold_work;
  out.heat = e.heat_particles + e.heat_walls;
  out.closure = sim.closure_error();
  return out;
}

std::vector<Row> walton_braun_restitution_case() {
  const std::string name = "walton_braun_restitution";
  std::vector<Row> rows;
  char q[112];
  for (double ratio : {0.25, 0.5, 0.81}) {
    const double e = std::sqrt(ratio);
    for (double v0 : {0.1, 1.0, 5.0}) {
      const HystereticImpact r = hysteretic_impact(ratio, v0, false, 4000.0);
      std::snprintf(q, sizeof q, "restitution, k1/k2 = %.2f, v0 = %.1f m/s [-]", ratio, v0);
      rows.push_back(compare(name, q, e, r.restitution, 0.005));
    }
    const HystereticImpact r = hysteretic_impact(ratio, 1.0, true, 4000.0);
    std::snprintf(q, sizeof q, "restitution on a wall, k1/k2 = %.2f, v0 = 1 m/s [-]", ratio);
    rows.push_back(compare(name, q, e, r.restitution, 0.005));
  }
  return rows;
}

std::vector<Row> walton_braun_ledger_case() {
  const std::string name = "walton_braun_ledger";
  std::vector<Row> rows;
  char q[112];
  for (bool wall : {false, true}) {
    const double ratio = 0.5;
    // 1/2 m* v^2 (1 - e^2), e^2 = k1/k2: what the spring does not give back
    const HystereticImpact r = hysteretic_impact(ratio, 1.0, wall, 40000.0);
    const double expected = r.impact_energy * (1.0 - ratio);
    const char* where = wall ? "sphere on a wall" : "two spheres";
    std::snprintf(q, sizeof q, "plastic work booked, %s [J]", where);
    rows.push_back(compare(name, q, expected, r.plastic_work, 1e-6));
    // (the heat is read back from temperatures of 300 K that rise by ~1 mK in 40,000 steps,
    // each step's rise rounded to ~6e-14 K: ~1e-7 of it)
    std::snprintf(q, sizeof q, "heat made from it (routing: all), %s [J]", where);
    rows.push_back(compare(name, q, r.plastic_work, r.heat, 1e-6));
    std::snprintf(q, sizeof q, "ledger closure / impact energy, %s [-]", where);
    rows.push_back(at_most(name, q, r.closure / r.impact_energy, 1e-6));
  }
  return rows;
}

}  // namespace

void register_plastic_cases(std::vector<Case>& cases) {
  cases.push_back({"walton_braun_restitution",
                   "hysteretic law: e = sqrt(k1/k2) at three speeds and ratios, and on a wall",
                   walton_braun_restitution_case});
  cases.push_back({"walton_braun_ledger",
                   "hysteretic law: plastic work 1/2 m* v^2 (1 - e^2) booked as heat",
                   walton_braun_ledger_case});
}

}  // namespace tdem::validation
