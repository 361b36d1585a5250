#include "tdem/validation/scenes.hpp"

#include <cmath>
#include <numbers>

#include "tdem/core/rng.hpp"
#include "tdem/sim/time_step.hpp"

namespace tdem::validation {

Material make_material(const std::string& name, double youngs_modulus, double poisson_ratio,
                       double density, double restitution, double friction) {
  Material m;
  m.name = name;
  m.youngs_modulus = youngs_modulus;
  m.poisson_ratio = poisson_ratio;
  m.density = density;
  m.restitution = restitution;
  m.friction = friction;
  return m;
}

template <int D>
void add_box_walls(Simulation<D>& sim, const Vec<D>& lo, const Vec<D>& hi, int material) {
  for (int d = 0; d < D; ++d) {
    for (int side = 0; side < 2; ++side) {
      Wall<D> w;
      w.kind = WallKind::plane;
      w.material = material;
      w.point = side == 0 ? lo : hi;
      w.normal = Vec<D>{};
      w.normal[d] = side == 0 ? 1.0 : -1.0;
      w.name = std::string(side == 0 ? "min_" : "max_") + "xyz"[d];
      sim.walls.push_back(w);
    }
  }
}

SlidingResult run_sliding_sphere() {
  // A soft 10 mm sphere (E = 1e8 Pa keeps the Rayleigh step at ~1e-4 s) on a plane.
  Simulation<3> sim;
  const int mat = sim.materials.add(make_material("soft", 1e8, 0.3, 7800.0, 0.5, 0.3));
  sim.materials.finalize(DampingModel::calibrated);
  const double radius = 0.01, g = 9.81, v0 = 1.0;
  Wall<3> floor;
  floor.point = Vec3{{0, 0, 0}};
  floor.normal = Vec3{{0, 0, 1}};
  floor.material = mat;
  floor.name = "floor";
  sim.walls.push_back(floor);
  // start at the static Hertz overlap so that the sphere does not bounce
  const double mass = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius * 7800.0;
  const double e_star = sim.materials.pair(mat, mat).e_star;
  const double delta0 = std::pow(mass * g / (4.0 / 3.0 * e_star * std::sqrt(radius)), 2.0 / 3.0);
  sim.particles.add(Vec3{{0, 0, radius - delta0}}, radius, mat);
  sim.particles.v[0] = Vec3{{v0, 0, 0}};
  sim.params.gravity = Vec3{{0, 0, -g}};
  sim.params.dt = 0.2 * rayleigh_time(sim.materials[mat], radius);
  sim.setup();
  // sliding lasts 2 v0 / (7 mu g) = 0.097 s; run three times that to let the spring settle
  const double t_end = 3.0 * 2.0 * v0 / (7.0 * 0.3 * g);
  while (sim.time() < t_end) sim.step();
  SlidingResult r;
  r.v0 = v0;
  r.v_final = sim.particles.v[0][0];
  r.spin_speed = sim.particles.w[0][1] * radius;
  r.mass = mass;
  r.heat_particle = sim.particles.heat_capacity[0] * (sim.particles.temperature[0] - 300.0) +
                    sim.particles.heat_pending[0];
  r.heat_wall = sim.walls[0].heat;
  return r;
}

template <int D>
Simulation<D> make_elastic_gas(int n, double fraction, unsigned seed) {
  Simulation<D> sim;
  const int mat = sim.materials.add(make_material("steel", 2e11, 0.29, 7800.0, 1.0, 0.0));
  sim.materials.finalize(DampingModel::calibrated);
  sim.params.thermal = false;
  const double radius = 1e-3;
  const double particle_volume = D == 3 ? 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3)
                                        : std::numbers::pi * radius * radius;
  const double side = std::pow(n * particle_volume / fraction, 1.0 / D);
  Vec<D> lo{}, hi{};
  for (int d = 0; d < D; ++d) hi[d] = side;
  add_box_walls(sim, lo, hi, mat);
  Rng rng(seed);
  // random sequential insertion without overlap (dilute, so it always succeeds)
  while (static_cast<int>(sim.particles.size()) < n) {
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = rng.uniform(1.05 * radius, side - 1.05 * radius);
    bool free = true;
    for (std::size_t j = 0; j < sim.particles.size() && free; ++j)
      free = norm2(sim.particles.x[j] - x) > 4.2 * radius * radius;
    if (!free) continue;
    const std::size_t i = sim.particles.add(x, radius, mat);
    Vec<D> dir;
    double len2 = 0.0;
    do {
      for (int d = 0; d < D; ++d) dir[d] = rng.uniform(-1.0, 1.0);
      len2 = norm2(dir);
    } while (len2 > 1.0 || len2 < 1e-4);
    sim.particles.v[i] = dir * (rng.uniform(0.5, 1.5) / std::sqrt(len2));
  }
  return sim;
}

template void add_box_walls<2>(Simulation<2>&, const Vec2&, const Vec2&, int);
template void add_box_walls<3>(Simulation<3>&, const Vec3&, const Vec3&, int);
template Simulation<2> make_elastic_gas<2>(int, double, unsigned);
template Simulation<3> make_elastic_gas<3>(int, double, unsigned);

}  // namespace tdem::validation
