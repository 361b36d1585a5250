#pragma once
// Geometry checks of a scenario's particles (overlaps, walls) and the spatial hash that
// both the checks and random insertion use.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "tdem/scenario/scenario.hpp"

namespace tdem::scenario {

/// Signed distance of a point from a wall's surface, positive on the particles' side [m].
double wall_clearance(const WallConfig& w, const Vec3d& x);

/// Squared distance of two points [m^2].
inline double distance2(const Vec3d& a, const Vec3d& b) {
  double s = 0.0;
  for (int d = 0; d < 3; ++d) s += (a[d] - b[d]) * (a[d] - b[d]);
  return s;
}

/// Uniform grid of cells hashed by integer coordinates; finds every point within one cell
/// edge of a query point.
class SpatialHash {
 public:
  explicit SpatialHash(double cell) : m_cell(cell) {}
  double cell() const { return m_cell; }
  void insert(int index, const Vec3d& x) { m_cells[key(coords(x))].push_back(index); }
  /// Calls f(index) for every point in the 27 cells around x (9 in 2D, z = 0).
  template <class F>
  void for_each_near(const Vec3d& x, F&& f) const {
    const auto c = coords(x);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = m_cells.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == m_cells.end()) continue;
          for (int j : it->second) f(j);
        }
  }

 private:
  /// Integer cell coordinates, clamped to +-2^52 so that far or tiny-celled points (1e100
  /// m, cells of 1e-100 m) convert without overflow; clamped points share edge cells.
  std::array<long, 3> coords(const Vec3d& x) const {
    constexpr double kMax = 4503599627370496.0;  // 2^52
    const auto c = [&](double v) {
      return static_cast<long>(std::clamp(std::floor(v / m_cell), -kMax, kMax));
    };
    return {c(x[0]), c(x[1]), c(x[2])};
  }
  static std::uint64_t key(const std::array<long, 3>& c) {
    const auto u = [](long v) { return static_cast<std::uint64_t>(v) & 0x1fffffULL; };
    return u(c[0]) | (u(c[1]) << 21) | (u(c[2]) << 42);
  }
  double m_cell;
  std::unordered_map<std::uint64_t, std::vector<int>> m_cells;
};

/// "particle 7 (entry 7 of the [[particles]] block at line 30)" and the file:line to name.
std::string describe_particle(const Scenario& s, std::size_t index);
std::string particle_file(const Scenario& s, const ParticleSpec& p);

/// Applies the [[region]] blocks in order (later regions win); warns about empty ones.
void apply_regions(Scenario& s);

/// Throws InputError when particles overlap beyond their blocks' overlap_tolerance, when a
/// particle lies outside a wall, or when the contact-radius correction has no single E.
void check_particles(const Scenario& s);

}  // namespace tdem::scenario
