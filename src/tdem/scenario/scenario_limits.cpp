#include "tdem/scenario/scenario_limits.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "tdem/core/error.hpp"
#include "tdem/scenario/scenario_checks.hpp"
#include "tdem/scenario/scenario_stages.hpp"
#include "tdem/scenario/toml_reader.hpp"

namespace tdem::scenario {

std::uint64_t physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return 0;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page);
}

std::string format_bytes(double bytes) {
  if (bytes >= 1e9) return fmt::format("{:.3g} GB", bytes / 1e9);
  if (bytes >= 1e6) return fmt::format("{:.3g} MB", bytes / 1e6);
  return fmt::format("{:.3g} kB", bytes / 1e3);
}

long planned_particle_count(const ParticleBlockConfig& b) {
  switch (b.source) {
    case ParticleSource::list:
      return static_cast<long>(b.positions.size());
    case ParticleSource::lattice:
      return b.counts[0] * b.counts[1] * b.counts[2];  // each <= 1e6, product <= 1e8
    case ParticleSource::random:
      return b.count;
    case ParticleSource::csv:
    case ParticleSource::lammps_dump:
      return -1;
  }
  return -1;
}

namespace {

const char* count_key(const ParticleBlockConfig& b) {
  switch (b.source) {
    case ParticleSource::list:
      return "particles.positions";
    case ParticleSource::lattice:
      return "particles.counts";
    case ParticleSource::random:
      return "particles.count";
    case ParticleSource::csv:
    case ParticleSource::lammps_dump:
      return "particles.file";
  }
  return "particles";
}

/// Refuses `total` particles (those of blocks 0..block) beyond the particle limit, and
/// with `memory` also beyond the machine's memory.
void check_total(const Scenario& s, int block, long in_block, long total, bool memory_too) {
  const ParticleBlockConfig& b = s.config.particle_blocks[block];
  const std::string& file = s.config.file;
  const int line = b.count_line > 0 ? b.count_line : b.line;
  const std::string earlier =
      total > in_block ? fmt::format(" ({} with the earlier blocks)", total) : "";
  if (total > s.limits.max_particles)
    throw InputError(file, line, count_key(b),
                     fmt::format("the block makes {} particles{}; expected at most {} "
                                 "particles in all blocks together",
                                 in_block, earlier, s.limits.max_particles));
  if (!memory_too || !s.limits.check_memory) return;
  const std::uint64_t memory = physical_memory_bytes();
  const double needed = static_cast<double>(total) * kBytesPerParticle;
  if (memory > 0 && needed > static_cast<double>(memory))
    throw InputError(
        file, line, count_key(b),
        fmt::format("the block makes {} particles{}, which would need about {} of memory "
                    "(about {:.0f} bytes each); this machine has {}: expected at most {} "
                    "particles here",
                    in_block, earlier, format_bytes(needed), kBytesPerParticle,
                    format_bytes(static_cast<double>(memory)),
                    static_cast<long>(static_cast<double>(memory) / kBytesPerParticle)));
}

}  // namespace

void check_planned_particles(const Scenario& s) {
  // the count limit over all blocks first (the same answer on every machine), then memory
  for (const bool memory_too : {false, true}) {
    long total = 0;
    const auto& blocks = s.config.particle_blocks;
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const long n = planned_particle_count(blocks[k]);
      if (n < 0) continue;
      total += n;  // each block <= 1e8, and the sum stops at the first one beyond 1e8
      check_total(s, static_cast<int>(k), n, total, memory_too);
    }
  }
}

void check_generated_particles(const Scenario& s, int block) {
  long in_block = 0;
  for (const ParticleSpec& p : s.particles) in_block += p.block == block;
  check_total(s, block, in_block, static_cast<long>(s.particles.size()), true);
}

void check_data_file(const Scenario& s, int block) {
  namespace fs = std::filesystem;
  const ParticleBlockConfig& b = s.config.particle_blocks[block];
  std::error_code ec;
  const fs::file_status st = fs::status(b.path, ec);
  const auto fail = [&](const std::string& why) {
    throw InputError(s.config.file, b.file_line, "particles.file",
                     fmt::format("\"{}\" (resolved to \"{}\") {}", b.file, b.path, why));
  };
  if (ec || !fs::exists(st)) fail("does not exist");
  if (fs::is_directory(st)) fail("is a directory; expected a particle data file");
  if (!fs::is_regular_file(st))
    fail("is not a regular file (a device, pipe or socket); expected a particle data file");
  const std::uintmax_t size = fs::file_size(b.path, ec);
  if (ec) fail("cannot be read: " + ec.message());
  if (size > s.limits.max_data_file_bytes)
    fail(fmt::format("is {} bytes; expected at most {} bytes ({})", size,
                     s.limits.max_data_file_bytes,
                     format_bytes(static_cast<double>(s.limits.max_data_file_bytes))));
}

void check_particle_values(const Scenario& s) {
  const ScenarioConfig& cfg = s.config;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const ParticleSpec& p = s.particles[i];
    for (double x : p.x)
      if (!(std::abs(x) <= kMaxMagnitude))
        throw InputError(particle_file(s, p), p.line, "particles",
                         fmt::format("particle {} (entry {} of the [[particles]] block at line "
                                     "{}) has its centre at ({:.6g}, {:.6g}, {:.6g}) m; expected "
                                     "coordinates of magnitude at most {:.0e} m",
                                     i, p.entry, cfg.particle_blocks[p.block].line, p.x[0], p.x[1],
                                     p.x[2], kMaxMagnitude));
    const Material& m = cfg.materials[p.material];
    const double mass = particle_mass(cfg, m, p.radius);
    const double capacity = mass * m.specific_heat;
    if (std::isnormal(mass) && std::isnormal(capacity) && std::isnormal(mass * p.radius * p.radius))
      continue;
    const ParticleBlockConfig& b = cfg.particle_blocks[p.block];
    throw InputError(
        cfg.file, b.line, "particles",
        fmt::format("a particle of radius {:.6g} m of material \"{}\" (density {:.6g} kg/m^3, "
                    "specific heat {:.6g} J/(kg K)) has mass {:.6g} kg and heat capacity {:.6g} "
                    "J/K; expected a radius and density whose mass and moment of inertia are "
                    "positive finite numbers",
                    p.radius, m.name, m.density, m.specific_heat, mass, capacity));
  }
}

void check_time_step(const Scenario& s, const TimeStepChoice& step) {
  const ScenarioConfig& cfg = s.config;
  const int line = cfg.simulation.dt_line > 0 ? cfg.simulation.dt_line : 0;
  if (!(step.dt > 0.0) || !std::isfinite(step.dt))
    throw InputError(cfg.file, line, "simulation.dt",
                     fmt::format("the time step is {:.4g} s (Rayleigh time {:.4g} s, Hertz "
                                 "collision time {:.4g} s); the particles' radii and materials "
                                 "must give a positive finite step",
                                 step.dt, step.rayleigh_time, step.hertz_time));
  if (step.explicit_dt && step.dt > step.critical_dt)
    throw InputError(
        cfg.file, line, "simulation.dt",
        fmt::format("{:.4g} s is above the stable limit of the explicit integration, "
                    "min(T_R, t_c / {:.0f}) = {:.4g} s (Rayleigh time of the smallest particle "
                    "T_R = {:.4g} s, Hertz collision time at impact_speed {:.4g} m/s t_c = {:.4g} "
                    "s); expected dt <= {:.4g} s, or leave dt out for the automatic step "
                    "min(dt_safety T_R, t_c / {:.0f}) = {:.4g} s",
                    step.dt, kMinStepsPerCollision, step.critical_dt, step.rayleigh_time,
                    cfg.simulation.impact_speed, step.hertz_time, step.critical_dt,
                    kStepsPerCollision, std::min(step.dt_rayleigh, step.dt_hertz)));
  const double steps = coupled_time(cfg) / step.dt;
  if (steps <= kMaxSteps) return;
  // name what sets the length: the given dt, else the duration, else the longest stage
  std::string key = "simulation.dt";
  int where = line;
  if (!step.explicit_dt && !cfg.stages_given) {
    key = "simulation.duration";
    where = cfg.simulation.duration_line;
  } else if (!step.explicit_dt) {
    const StageConfig* longest = nullptr;
    for (const StageConfig& st : cfg.stages)
      if (st.kind != StageKind::relax && (!longest || st.duration > longest->duration))
        longest = &st;
    key = "stage.duration";
    where = longest ? longest->line : 0;
  }
  throw InputError(cfg.file, where, key,
                   fmt::format("the time step {:.4g} s ({}) would take {:.3g} steps for the "
                               "{:.4g} s of coupled stages; expected at most {:.0e} steps: "
                               "shorten the stages or use larger particles",
                               step.dt, step.explicit_dt ? "given" : "automatic", steps,
                               coupled_time(cfg), kMaxSteps));
}

}  // namespace tdem::scenario
