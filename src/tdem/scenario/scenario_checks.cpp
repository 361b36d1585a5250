#include "tdem/scenario/scenario_checks.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "tdem/core/error.hpp"
#include "tdem/state/particle_store.hpp"
#include "tdem/wall/wall.hpp"

namespace tdem::scenario {

double wall_clearance(const WallConfig& w, const Vec3d& x) {
  Wall<3> wall;  // (the configured wall's geometry, in 3D components)
  wall.kind = w.kind;
  wall.radius = w.radius;
  for (int d = 0; d < 3; ++d) {
    wall.point[d] = w.point[d];
    wall.normal[d] = w.normal[d];
  }
  return wall.clearance(Vec3{{x[0], x[1], x[2]}});
}

namespace {

const char* source_name(ParticleSource s) {
  switch (s) {
    case ParticleSource::list:
      return "list";
    case ParticleSource::csv:
      return "csv";
    case ParticleSource::lammps_dump:
      return "lammps_dump";
    case ParticleSource::lattice:
      return "lattice";
    case ParticleSource::random:
      return "random";
  }
  return "?";
}

std::string format_point(const Vec3d& x, int dim) {
  return dim == 2 ? fmt::format("({:.6g}, {:.6g})", x[0], x[1])
                  : fmt::format("({:.6g}, {:.6g}, {:.6g})", x[0], x[1], x[2]);
}

/// The key a particle's error is reported under.
std::string particle_key(const Scenario& s, const ParticleSpec& p) {
  const auto& b = s.config.particle_blocks[p.block];
  if (b.source == ParticleSource::list) return "particles.positions";
  if (b.source == ParticleSource::csv || b.source == ParticleSource::lammps_dump)
    return "particles.file";
  return "particles";
}

[[noreturn]] void fail_particle(const Scenario& s, const ParticleSpec& p,
                                const std::string& message) {
  throw InputError(particle_file(s, p), p.line, particle_key(s, p), message);
}

}  // namespace

std::string particle_file(const Scenario& s, const ParticleSpec& p) {
  const auto& b = s.config.particle_blocks[p.block];
  if (b.source == ParticleSource::csv || b.source == ParticleSource::lammps_dump) return b.path;
  return s.config.file;
}

std::string describe_particle(const Scenario& s, std::size_t index) {
  const ParticleSpec& p = s.particles[index];
  const auto& b = s.config.particle_blocks[p.block];
  std::string where = fmt::format("entry {} of the {} [[particles]] block at line {}", p.entry,
                                  source_name(b.source), b.line);
  if (p.line > 0 && (b.source != ParticleSource::lattice && b.source != ParticleSource::random))
    where += fmt::format(", {}:{}", particle_file(s, p), p.line);
  return fmt::format("particle {} ({}) at {} with radius {:.6g} m", index, where,
                     format_point(p.x, s.config.dimension()), p.radius);
}

void apply_regions(Scenario& s) {
  const int dim = s.config.dimension();
  for (const RegionConfig& g : s.config.regions) {
    long hits = 0;
    for (ParticleSpec& p : s.particles) {
      bool inside = true;
      for (int d = 0; d < dim; ++d) inside = inside && p.x[d] >= g.min[d] && p.x[d] <= g.max[d];
      if (!inside) continue;
      ++hits;
      if (g.temperature) p.temperature = *g.temperature;
      if (g.fixed) p.flags = *g.fixed ? (p.flags | kFixedMotion) : (p.flags & ~kFixedMotion);
      if (g.fixed_temperature)
        p.flags =
            *g.fixed_temperature ? (p.flags | kFixedTemperature) : (p.flags & ~kFixedTemperature);
    }
    if (hits == 0)
      s.warnings.push_back(
          fmt::format("{}:{}: the [[region]] contains no particle centre", s.config.file, g.line));
  }
}

namespace {

void check_overlaps(const Scenario& s) {
  double r_max = 0.0;
  for (const auto& p : s.particles) r_max = std::max(r_max, p.radius);
  if (s.particles.empty()) return;
  SpatialHash grid(2.0 * r_max);
  const auto& blocks = s.config.particle_blocks;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const ParticleSpec& p = s.particles[i];
    grid.for_each_near(p.x, [&](int j) {
      const ParticleSpec& q = s.particles[j];
      const double r_sum = p.radius + q.radius;
      const double d2 = distance2(p.x, q.x);
      if (d2 >= r_sum * r_sum) return;
      const double overlap = r_sum - std::sqrt(d2);
      const double ratio = overlap / std::min(p.radius, q.radius);
      const double tol =
          std::min(blocks[p.block].overlap_tolerance, blocks[q.block].overlap_tolerance);
      if (ratio <= tol) return;
      fail_particle(
          s, p,
          fmt::format("{} overlaps {} by {:.4g} m = {:.4g} of the smaller radius; at "
                      "most overlap_tolerance = {} is accepted (set "
                      "particles.overlap_tolerance to accept more)",
                      describe_particle(s, i), describe_particle(s, j), overlap, ratio, tol));
    });
    grid.insert(static_cast<int>(i), p.x);
  }
}

void check_walls(const Scenario& s) {
  const auto& walls = s.config.walls;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const ParticleSpec& p = s.particles[i];
    const double tol = s.config.particle_blocks[p.block].overlap_tolerance;
    for (const WallConfig& w : walls) {
      const double c = wall_clearance(w, p.x);
      if (c >= p.radius * (1.0 - tol)) continue;
      const std::string_view side =
          with_geometry(w.kind, []<class G>() { return G::kParticleSide; });
      if (c < 0.0)
        fail_particle(s, p,
                      fmt::format("{} lies outside wall \"{}\" (line {}): its centre is {:.4g} m "
                                  "beyond the wall; particles must be on {}",
                                  describe_particle(s, i), w.name, w.line, -c, side));
      fail_particle(s, p,
                    fmt::format("{} cuts into wall \"{}\" (line {}) by {:.4g} m = {:.4g} of its "
                                "radius; at most overlap_tolerance = {} is accepted",
                                describe_particle(s, i), w.name, w.line, p.radius - c,
                                (p.radius - c) / p.radius, tol));
    }
  }
}

void check_contact_radius_correction(const Scenario& s) {
  const auto& t = s.config.thermal;
  if (!t.contact_radius_correction || s.particles.empty()) return;
  const auto& mats = s.config.materials;
  const Material& first = mats[s.particles.front().material];
  for (const auto& p : s.particles) {
    const Material& m = mats[p.material];
    if (m.youngs_modulus != first.youngs_modulus)
      throw InputError(s.config.file, t.contact_radius_correction_line,
                       "thermal.contact_radius_correction",
                       fmt::format("needs one particle Young's modulus, but materials \"{}\" "
                                   "(E = {} Pa) and \"{}\" (E = {} Pa) are both used",
                                   first.name, first.youngs_modulus, m.name, m.youngs_modulus));
  }
}

}  // namespace

void check_particles(const Scenario& s) {
  check_walls(s);
  check_overlaps(s);
  check_contact_radius_correction(s);
}

}  // namespace tdem::scenario
