#include "tdem/scenario/particle_sources.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "tdem/core/error.hpp"
#include "tdem/core/rng.hpp"
#include "tdem/scenario/particle_files.hpp"
#include "tdem/scenario/scenario_checks.hpp"
#include "tdem/state/particle_store.hpp"

namespace tdem::scenario {

ParticleSpec block_defaults(const Scenario& s, int block) {
  const ParticleBlockConfig& b = s.config.particle_blocks[block];
  ParticleSpec p;
  p.material = b.material.empty() ? -1 : s.config.material_index(b.material);
  p.temperature = b.temperature.value_or(s.config.thermal.initial_temperature);
  p.v = b.velocity;
  p.flags = static_cast<std::uint8_t>((b.fixed ? kFixedMotion : 0) |
                                      (b.fixed_temperature ? kFixedTemperature : 0));
  p.block = block;
  p.line = b.line;
  return p;
}

namespace {

void add_list(Scenario& s, int block) {
  const ParticleBlockConfig& b = s.config.particle_blocks[block];
  for (std::size_t k = 0; k < b.positions.size(); ++k) {
    ParticleSpec p = block_defaults(s, block);
    p.x = b.positions[k];
    p.radius = b.radius ? *b.radius : b.radii[k];
    if (!b.velocities.empty()) p.v = b.velocities[k];
    p.entry = static_cast<long>(k);
    p.line = b.position_lines[k];
    s.particles.push_back(p);
  }
}

/// 2D: triangular lattice, rows along x, odd rows shifted by half a spacing.
/// 3D: FCC as close-packed layers stacked ABC along z (each layer a 2D triangular lattice).
void add_lattice(Scenario& s, int block) {
  const ParticleBlockConfig& b = s.config.particle_blocks[block];
  const int dim = s.config.dimension();
  const double l = b.spacing;
  const double row = l * std::sqrt(3.0) / 2.0;    // row spacing [m]
  const double layer = l * std::sqrt(2.0 / 3.0);  // layer spacing [m]
  const long nz = dim == 3 ? b.counts[2] : 1;
  long entry = 0;
  for (long k = 0; k < nz; ++k) {
    const long stack = k % 3;  // A, B, C
    const double shift_x = stack == 1 ? 0.5 * l : 0.0;
    const double shift_y = static_cast<double>(stack) * row / 3.0;
    for (long j = 0; j < b.counts[1]; ++j) {
      for (long i = 0; i < b.counts[0]; ++i) {
        ParticleSpec p = block_defaults(s, block);
        p.x = b.origin;
        p.x[0] += static_cast<double>(i) * l + (j % 2 ? 0.5 * l : 0.0) + shift_x;
        p.x[1] += static_cast<double>(j) * row + shift_y;
        if (dim == 3) p.x[2] += static_cast<double>(k) * layer;
        p.radius = *b.radius;
        p.entry = entry++;
        s.particles.push_back(p);
      }
    }
  }
}

/// One radius of the block's distribution; a window that holds almost none of it is the
/// user's mistake.
double draw_radius(const Scenario& s, const ParticleBlockConfig& b, const RadiusDistribution& sizes,
                   Rng& rng) {
  try {
    return sizes.sample(rng);
  } catch (const std::runtime_error&) {
    throw InputError(
        s.config.file, b.line, "particles.distribution",
        fmt::format("no radius of 1e6 draws of the {} distribution (radius_mean "
                    "{:.6g} m, radius_sd {:.6g}) fell inside [radius_min, "
                    "radius_max] = [{:.6g}, {:.6g}] m; widen the window or "
                    "narrow the distribution",
                    b.distribution == RadiusDistributionKind::normal ? "normal" : "lognormal",
                    b.radius_mean, b.radius_sd, b.radius_min, b.radius_max));
  }
}

void add_random(Scenario& s, int block) {
  const ParticleBlockConfig& b = s.config.particle_blocks[block];
  const int dim = s.config.dimension();
  Rng rng(s.config.simulation.seed * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(block));
  double r_max = b.radius_max;
  for (const auto& p : s.particles) r_max = std::max(r_max, p.radius);
  SpatialHash grid(2.0 * r_max);
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    grid.insert(static_cast<int>(i), s.particles[i].x);

  // A request beyond random close packing cannot succeed: say so without trying.
  double box = 1.0;
  for (int d = 0; d < dim; ++d) box *= b.box_max[d] - b.box_min[d];
  const double r_mean = 0.5 * (b.radius_min + b.radius_max);
  const double one = dim == 3 ? 4.0 / 3.0 * std::numbers::pi * r_mean * r_mean * r_mean
                              : std::numbers::pi * r_mean * r_mean;
  const double fill = static_cast<double>(b.count) * one / box;
  const double packing_limit = dim == 3 ? 0.64 : 0.82;
  if (fill > packing_limit)
    throw InputError(s.config.file, b.line, "particles.count",
                     fmt::format("{} particles of mean radius {:.4g} m would fill {:.2f} of the "
                                 "box, more than random close packing ({}) allows: enlarge the "
                                 "box or lower count or radius",
                                 b.count, r_mean, fill, packing_limit));

  // attempts x count trials in all, and at most kStallFactor x attempts in a row for one
  // particle (a box that walls or earlier particles fill gives up at once instead of
  // trying attempts x count times)
  constexpr long kStallFactor = 10;
  const long max_tries = std::min(b.attempts * b.count, s.limits.max_insertion_trials);
  const long max_stall = kStallFactor * b.attempts;
  long placed = 0, tries = 0, stall = 0;
  const RadiusDistribution sizes{b.distribution, b.radius_min, b.radius_max, b.radius_mean,
                                 b.radius_sd};
  double r = draw_radius(s, b, sizes, rng);
  while (placed < b.count && tries < max_tries && stall < max_stall) {
    ++tries;
    ++stall;
    Vec3d x{};
    for (int d = 0; d < dim; ++d) x[d] = rng.uniform(b.box_min[d] + r, b.box_max[d] - r);
    bool ok = true;
    for (const WallConfig& w : s.config.walls) ok = ok && wall_clearance(w, x) >= r;
    if (!ok) continue;
    grid.for_each_near(x, [&](int j) {
      const ParticleSpec& q = s.particles[j];
      if (distance2(x, q.x) < (r + q.radius) * (r + q.radius)) ok = false;
    });
    if (!ok) continue;
    ParticleSpec p = block_defaults(s, block);
    p.x = x;
    p.radius = r;
    p.entry = placed++;
    grid.insert(static_cast<int>(s.particles.size()), x);
    s.particles.push_back(p);
    r = draw_radius(s, b, sizes, rng);
    stall = 0;
  }
  if (placed == b.count) return;
  throw InputError(
      s.config.file, b.line, "particles.count",
      fmt::format("random insertion placed only {} of {} particles after {} "
                  "attempts ({} per particle{}); the request would fill {:.2f} of "
                  "the box, and random insertion rarely exceeds ~{} in {}D: enlarge "
                  "the box, lower count or radius, or raise attempts",
                  placed, b.count, tries, b.attempts,
                  stall >= max_stall ? fmt::format(", the last {} in a row without a place", stall)
                                     : std::string(),
                  fill, dim == 3 ? "0.35" : "0.5", dim));
}

}  // namespace

void generate_block_particles(Scenario& s, int block) {
  switch (s.config.particle_blocks[block].source) {
    case ParticleSource::list:
      add_list(s, block);
      break;
    case ParticleSource::csv:
      read_csv_particles(s, block);
      break;
    case ParticleSource::lammps_dump:
      read_lammps_dump_particles(s, block);
      break;
    case ParticleSource::lattice:
      add_lattice(s, block);
      break;
    case ParticleSource::random:
      add_random(s, block);
      break;
  }
}

}  // namespace tdem::scenario
