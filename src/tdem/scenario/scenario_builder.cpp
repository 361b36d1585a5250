#include "tdem/scenario/scenario_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "tdem/contact/contact_laws.hpp"
#include "tdem/neighbor/spatial_order.hpp"
#include "tdem/sim/time_step.hpp"

namespace tdem::scenario {

double particle_mass(const ScenarioConfig& cfg, const Material& m, double radius) {
  constexpr double kPi = std::numbers::pi;
  if (cfg.dimension() == 2 && cfg.simulation.mass_model_2d == MassModel2D::cylinder)
    return kPi * radius * radius * cfg.simulation.thickness * m.density;
  return 4.0 / 3.0 * kPi * radius * radius * radius * m.density;
}

namespace {

template <int D>
Vec<D> to_vec(const Vec3d& v) {
  Vec<D> out;
  for (int d = 0; d < D; ++d) out[d] = v[d];
  return out;
}

}  // namespace

TimeStepChoice choose_time_step(const Scenario& s) {
  const ScenarioConfig& cfg = s.config;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  TimeStepChoice c;
  c.rayleigh_time = kInf;
  const MaterialTable table = material_table(cfg, nullptr);
  const int hertz = *find_law(HertzMindlinLaw::kName);
  // smallest radius per material among the particles; the Rayleigh time of the materials
  // whose law is elastic Hertz-Mindlin (the others set their stiffness themselves)
  std::vector<double> r_min(cfg.materials.size(), kInf);
  for (const ParticleSpec& p : s.particles) {
    r_min[p.material] = std::min(r_min[p.material], p.radius);
    if (cfg.materials[p.material].contact_law == hertz)
      c.rayleigh_time =
          std::min(c.rayleigh_time, rayleigh_time(cfg.materials[p.material], p.radius));
  }
  const double v0 = cfg.simulation.impact_speed;
  c.hertz_time = kInf;
  c.collision_law = std::string(HertzMindlinLaw::kName);
  // the collision time of pair (a, b) by its law, for m*, R* [kg, m]
  auto collision = [&](int a, int b, double m_eff, double r_eff) {
    const PairParams& pp = table.pair(a, b);
    const PairConstants q = PairConstants::of(pp, ContactOptions{});
    const double t =
        with_law(pp.law, [&]<class Law>() { return Law::collision_time(m_eff, r_eff, v0, q); });
    if (t < c.hertz_time) {
      c.hertz_time = t;
      c.collision_law = std::string(law_info(pp.law).name);
    }
  };
  for (std::size_t a = 0; a < r_min.size(); ++a) {
    if (!std::isfinite(r_min[a])) continue;
    const Material& ma = cfg.materials[a];
    const double mass_a = particle_mass(cfg, ma, r_min[a]);
    for (std::size_t b = a; b < r_min.size(); ++b) {
      if (!std::isfinite(r_min[b])) continue;
      const Material& mb = cfg.materials[b];
      const double mass_b = particle_mass(cfg, mb, r_min[b]);
      const double m_eff = mass_a * mass_b / (mass_a + mass_b);
      const double r_eff = r_min[a] * r_min[b] / (r_min[a] + r_min[b]);
      collision(static_cast<int>(a), static_cast<int>(b), m_eff, r_eff);
    }
    for (const WallConfig& w : cfg.walls)
      collision(static_cast<int>(a), cfg.material_index(w.material), mass_a, r_min[a]);
  }
  c.dt_rayleigh = cfg.simulation.dt_safety * c.rayleigh_time;
  c.dt_hertz = c.hertz_time / kStepsPerCollision;
  c.critical_dt = std::min(c.rayleigh_time, c.hertz_time / kMinStepsPerCollision);
  if (cfg.simulation.dt) {
    c.dt = *cfg.simulation.dt;
    c.explicit_dt = true;
    c.limited_by = "explicit";
  } else if (c.dt_hertz < c.dt_rayleigh) {
    c.dt = c.dt_hertz;
    c.limited_by = "hertz";
  } else {
    c.dt = c.dt_rayleigh;
    c.limited_by = "rayleigh";
  }
  return c;
}

MaterialTable material_table(const ScenarioConfig& cfg, const StageContactOverride* contact) {
  MaterialTable table;
  for (Material m : cfg.materials) {
    if (contact && contact->friction) m.friction = *contact->friction;
    if (contact && contact->rolling_friction) m.rolling_friction = *contact->rolling_friction;
    table.add(m);
  }
  for (const MaterialPairConfig& p : cfg.material_pairs) {
    PairOverride o;
    o.a = cfg.material_index(p.a);
    o.b = cfg.material_index(p.b);
    o.restitution = p.restitution;
    o.contact_law = p.contact_law;
    o.law_values = p.law_values;
    o.friction = contact && contact->friction ? contact->friction : p.friction;
    o.rolling_friction =
        contact && contact->rolling_friction ? contact->rolling_friction : p.rolling_friction;
    table.set_override(o);
  }
  table.finalize(cfg.simulation.damping_model);
  return table;
}

template <int D>
void build_simulation(const Scenario& s, const TimeStepChoice& step, Simulation<D>& sim) {
  const ScenarioConfig& cfg = s.config;
  if (cfg.dimension() != D) throw std::logic_error("build_simulation: dimension mismatch");
  sim.materials = material_table(cfg);

  for (const WallConfig& c : cfg.walls) {
    Wall<D> w;
    w.name = c.name;
    w.kind = c.kind;
    w.point = to_vec<D>(c.point);
    w.normal = to_vec<D>(c.normal);
    w.radius = c.radius;
    w.material = cfg.material_index(c.material);
    w.velocity = to_vec<D>(c.velocity);
    w.mass = c.mass;
    w.thermal = c.thermal;
    w.temperature = c.temperature;
    w.heat_flux = c.heat_flux;
    sim.walls.push_back(w);
  }

  double r_max = 0.0;
  for (const ParticleSpec& p : s.particles) {
    const std::size_t i = sim.particles.add(to_vec<D>(p.x), p.radius, p.material, p.temperature);
    sim.particles.v[i] = to_vec<D>(p.v);
    sim.particles.flags[i] = p.flags;
    r_max = std::max(r_max, p.radius);
  }
  // Neighbours in space close in memory (the pair loop's reads stay in the caches at any N;
  // ids keep the input order): by cells of edge r_max.
  sim.particles.permute(spatial_order<D>(sim.particles.x, spatial_order_cell(r_max)));

  SimParams<D>& prm = sim.params;
  prm.dt = step.dt;
  prm.gravity = to_vec<D>(cfg.simulation.gravity);
  prm.skin = cfg.simulation.skin;
  prm.mass_model = cfg.simulation.mass_model_2d;
  prm.thickness = cfg.simulation.thickness;
  prm.contact.rolling_resistance = cfg.simulation.rolling_resistance;
  prm.contact.conduction = cfg.thermal.conduction;
  prm.contact.contact_radius_factor = 1.0;
  if (cfg.thermal.contact_radius_correction && !s.particles.empty()) {
    const double e_sim = cfg.materials[s.particles.front().material].youngs_modulus;
    prm.contact.contact_radius_factor = std::cbrt(e_sim / *cfg.thermal.contact_radius_correction);
  }
  prm.frictional_heat = cfg.thermal.frictional_heat;
  prm.damping_heat = cfg.thermal.damping_heat;
  prm.thermal = cfg.thermal.enabled;
  prm.thermal_expansion = cfg.thermal.thermal_expansion;
  prm.reference_temperature = cfg.thermal.reference_temperature;
  prm.thermal_interval = cfg.thermal.interval;
  prm.thermal_substep = cfg.thermal.substep;
}

template void build_simulation<2>(const Scenario&, const TimeStepChoice&, Simulation<2>&);
template void build_simulation<3>(const Scenario&, const TimeStepChoice&, Simulation<3>&);

}  // namespace tdem::scenario
