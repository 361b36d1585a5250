#include "tdem/thermal/lattice_packing.hpp"

#include <cmath>

#include "tdem/core/rng.hpp"

namespace tdem {

namespace {

struct Placer {
  Simulation<2>& sim;
  const TriangularLattice& lat;
  Rng rng;
  Placer(Simulation<2>& s, const TriangularLattice& l) : sim(s), lat(l), rng(l.seed) {}

  std::size_t add(Vec2 x) {
    double r = lat.radius;
    if (lat.radius_spread > 0.0) r *= 1.0 + lat.radius_spread * rng.uniform(-1.0, 1.0);
    if (lat.jitter > 0.0)
      for (int d = 0; d < 2; ++d) x[d] += lat.jitter * lat.spacing * rng.uniform(-1.0, 1.0);
    const std::size_t k = sim.particles.add(x, r, lat.material, lat.temperature);
    if (lat.hold) sim.particles.flags[k] |= kFixedMotion;
    return k;
  }
};

Vec2 node_position(const TriangularLattice& lat, int i, int j, Vec2 origin) {
  const double h = lat.spacing * std::sqrt(3.0) / 2.0;
  return origin + Vec2{{(i + 0.5 * (j & 1)) * lat.spacing, j * h}};
}

}  // namespace

std::size_t add_lattice_strip(Simulation<2>& sim, const TriangularLattice& lattice, int columns,
                              int rows, Vec2 origin) {
  Placer place(sim, lattice);
  const std::size_t first = sim.particles.size();
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) place.add(node_position(lattice, i, j, origin));
  return first;
}

std::size_t add_lattice_disk(Simulation<2>& sim, const TriangularLattice& lattice,
                             double patch_radius, Vec2 origin) {
  Placer place(sim, lattice);
  const double h = lattice.spacing * std::sqrt(3.0) / 2.0;
  const int j_max = static_cast<int>(patch_radius / h) + 1;
  const int i_max = static_cast<int>(patch_radius / lattice.spacing) + 2;
  std::size_t centre = sim.particles.size();
  for (int j = -j_max; j <= j_max; ++j)
    for (int i = -i_max; i <= i_max; ++i) {
      const Vec2 x = node_position(lattice, i, j, origin);
      if (norm2(x - origin) > patch_radius * patch_radius) continue;
      const std::size_t k = place.add(x);
      if (i == 0 && j == 0) centre = k;
    }
  return centre;
}

}  // namespace tdem
