#include "tdem/scenario/scenario_sections.hpp"

#include <fmt/format.h>

#include <filesystem>

namespace tdem::scenario {

namespace {

constexpr long kMaxParticles = 100'000'000;

void read_list(TableReader& r, int dim, ParticleBlockConfig& b) {
  b.positions = r.vector_list("positions", dim, &b.position_lines);
  b.count_line = r.line_of("positions");
  if (b.positions.empty())
    r.fail("positions",
           fmt::format("is required: an array of [x, y{}] centres [m]", dim == 3 ? ", z" : ""));
  if (b.positions.size() > static_cast<std::size_t>(kMaxParticles))
    r.fail("positions", fmt::format("more than {} particles", kMaxParticles));
  const bool has_radius = r.has("radius"), has_radii = r.has("radii");
  if (has_radius == has_radii)
    r.fail(has_radii ? "radii" : "radius",
           "give either radius = r (all particles) or radii = [r1, r2, ...], not both");
  if (has_radius) {
    b.radius = r.required_number("radius", Range::positive("radius"));
  } else {
    b.radii = r.number_list("radii", Range::positive("radius"));
    if (b.radii.size() != b.positions.size())
      r.fail("radii", fmt::format("has {} entries but positions has {}", b.radii.size(),
                                  b.positions.size()));
  }
  if (r.has("velocities")) {
    if (r.has("velocity")) r.fail("velocities", "give either velocity or velocities, not both");
    b.velocities = r.vector_list("velocities", dim, nullptr);
    if (b.velocities.size() != b.positions.size())
      r.fail("velocities", fmt::format("has {} entries but positions has {}", b.velocities.size(),
                                       b.positions.size()));
  }
}

void read_data_file(TableReader& r, const ScenarioConfig& cfg, ParticleBlockConfig& b) {
  namespace fs = std::filesystem;
  b.file = r.required_string("file");
  b.file_line = r.line_of("file");
  b.count_line = b.file_line;
  const fs::path p(b.file);
  b.path = p.is_absolute() ? p.string() : (fs::path(cfg.base_dir) / p).lexically_normal().string();
}

void read_lattice(TableReader& r, int dim, ParticleBlockConfig& b) {
  b.spacing = r.required_number("spacing", Range::positive("spacing"));
  if (!r.has("counts"))
    r.fail("counts",
           fmt::format("is required: particles per axis, [nx, ny{}]", dim == 3 ? ", nz" : ""));
  const auto counts = r.integer_list("counts", 1, 1'000'000);
  b.count_line = r.line_of("counts");
  if (static_cast<int>(counts.size()) != dim)
    r.fail("counts",
           fmt::format("expected {} counts (dimension = {}), got {}", dim, dim, counts.size()));
  double total = 1.0;
  for (int d = 0; d < dim; ++d) {
    b.counts[d] = counts[d];
    total *= static_cast<double>(counts[d]);
  }
  if (total > static_cast<double>(kMaxParticles))
    r.fail("counts",
           fmt::format("would make {:.3g} particles; expected at most {}", total, kMaxParticles));
  b.origin = r.vector("origin", dim, Vec3d{});
  b.radius = r.number("radius", 0.5 * b.spacing, Range::positive("radius"));
}

void read_random(TableReader& r, int dim, ParticleBlockConfig& b) {
  b.box_min = r.required_vector("box_min", dim);
  b.box_max = r.required_vector("box_max", dim);
  for (int d = 0; d < dim; ++d)
    if (!(b.box_max[d] > b.box_min[d]))
      r.fail("box_max", fmt::format("must exceed box_min in every component (axis {}: {} <= {})", d,
                                    b.box_max[d], b.box_min[d]));
  b.count = r.integer("count", 0, 1, kMaxParticles);
  if (!r.has("count")) r.fail("count", "is required (number of particles to insert, >= 1)");
  b.count_line = r.line_of("count");
  const bool has_radius = r.has("radius");
  const bool has_range = r.has("radius_min") || r.has("radius_max");
  if (has_radius == has_range)
    r.fail(has_range ? "radius_min" : "radius",
           "give either radius = r or radius_min and radius_max, not both");
  if (has_radius) {
    b.radius = r.required_number("radius", Range::positive("radius"));
    b.radius_min = b.radius_max = *b.radius;
  } else {
    b.radius_min = r.required_number("radius_min", Range::positive("radius_min"));
    b.radius_max = r.required_number("radius_max", Range::positive("radius_max"));
    if (b.radius_max < b.radius_min)
      r.fail("radius_max", fmt::format("{} is out of range; expected radius_max >= radius_min = {}",
                                       b.radius_max, b.radius_min));
  }
  const std::string dist = r.choice("distribution", "uniform", {"uniform", "normal", "lognormal"});
  if (dist != "uniform") {
    if (has_radius)
      r.fail("distribution", "a " + dist + " distribution needs radius_min and radius_max "
             "(its truncation window), not radius");
    b.distribution =
        dist == "normal" ? RadiusDistributionKind::normal : RadiusDistributionKind::lognormal;
    b.radius_mean = r.required_number("radius_mean", Range::positive("radius_mean"));
    b.radius_sd = r.required_number("radius_sd", Range::positive("radius_sd"));
    if (b.radius_mean < b.radius_min || b.radius_mean > b.radius_max)
      r.fail("radius_mean", fmt::format("{} is out of range; expected radius_min <= radius_mean "
                                        "<= radius_max ({} to {})",
                                        b.radius_mean, b.radius_min, b.radius_max));
  }
  for (int d = 0; d < dim; ++d)
    if (b.box_max[d] - b.box_min[d] < 2.0 * b.radius_max)
      r.fail("box_max", fmt::format("the box is narrower than a particle along axis {} ({} m < "
                                    "2 r = {} m)",
                                    d, b.box_max[d] - b.box_min[d], 2.0 * b.radius_max));
  b.attempts = r.integer("attempts", 1000, 1, 1'000'000);
}

}  // namespace

ParticleBlockConfig read_particle_block(TableReader& r, const ScenarioConfig& cfg) {
  const int dim = cfg.dimension();
  ParticleBlockConfig b;
  b.line = r.line();
  const std::string source =
      r.choice("source", "list", {"list", "csv", "lammps_dump", "lattice", "random"});
  b.source = source == "csv"           ? ParticleSource::csv
             : source == "lammps_dump" ? ParticleSource::lammps_dump
             : source == "lattice"     ? ParticleSource::lattice
             : source == "random"      ? ParticleSource::random
                                       : ParticleSource::list;
  b.material = r.string("material", "");
  if (!b.material.empty()) {
    require_material(r, cfg, "material", b.material);
  }
  if (b.source == ParticleSource::lammps_dump) {
    b.types = r.string_list("types");
    for (const auto& t : b.types) require_material(r, cfg, "types", t);
  }
  const bool material_optional = b.source == ParticleSource::csv ||
                                 (b.source == ParticleSource::lammps_dump && !b.types.empty());
  if (b.material.empty() && !material_optional)
    r.fail("material", "is required (the name of a [[material]])");
  b.temperature = r.optional_number("temperature", Range::positive("temperature"));
  b.velocity = r.vector("velocity", dim, Vec3d{});
  b.fixed = r.boolean("fixed", false);
  b.fixed_temperature = r.boolean("fixed_temperature", false);
  b.overlap_tolerance =
      r.number("overlap_tolerance", 1e-3, Range::closed(0.0, 0.5, "overlap_tolerance"));
  switch (b.source) {
    case ParticleSource::list:
      read_list(r, dim, b);
      break;
    case ParticleSource::csv:
    case ParticleSource::lammps_dump:
      read_data_file(r, cfg, b);
      break;
    case ParticleSource::lattice:
      read_lattice(r, dim, b);
      break;
    case ParticleSource::random:
      read_random(r, dim, b);
      break;
  }
  return b;
}

RegionConfig read_region(TableReader& r, const ScenarioConfig& cfg) {
  const int dim = cfg.dimension();
  RegionConfig g;
  g.line = r.line();
  g.min = r.required_vector("min", dim);
  g.max = r.required_vector("max", dim);
  for (int d = 0; d < dim; ++d)
    if (!(g.max[d] > g.min[d]))
      r.fail("max", fmt::format("must exceed min in every component (axis {}: {} <= {})", d,
                                g.max[d], g.min[d]));
  g.temperature = r.optional_number("temperature", Range::positive("temperature"));
  g.fixed = r.optional_boolean("fixed");
  g.fixed_temperature = r.optional_boolean("fixed_temperature");
  if (!g.temperature && !g.fixed && !g.fixed_temperature)
    r.fail("min", "the region sets nothing; give temperature, fixed or fixed_temperature");
  return g;
}

}  // namespace tdem::scenario
