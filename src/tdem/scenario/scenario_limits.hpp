#pragma once
// What a scenario may ask for before anything is spent on it: particle counts against the
// limit and the machine's memory, data-file sizes, physically meaningful particles, and
// the explicit time step against its stability limit (docs/INPUT.md, "Checking"). Each
// check throws InputError naming the file, line and key.
#include <cstdint>
#include <string>

#include "tdem/scenario/scenario.hpp"
#include "tdem/scenario/scenario_builder.hpp"

namespace tdem::scenario {

/// Largest scenario file read [bytes] (a pipe or device is read up to this much).
inline constexpr std::uint64_t kMaxScenarioFileBytes = 64ULL << 20;

/// Estimated memory of one particle through set-up and a run [bytes]: its ParticleSpec,
/// the particle store, neighbour rows with contact histories, cells and wall candidates.
inline constexpr double kBytesPerParticle = 2048.0;

/// Most mechanical steps a scenario may take in all its coupled stages.
inline constexpr double kMaxSteps = 1e12;

/// Physical memory of this machine [bytes]; 0 when unknown.
std::uint64_t physical_memory_bytes();

/// How many particles a block will make before it is generated (list, lattice, random),
/// or -1 when only reading its file tells (csv, lammps_dump).
long planned_particle_count(const ParticleBlockConfig& b);

/// Refuses the blocks' planned particles when they exceed s.limits.max_particles in all,
/// or when their estimated memory exceeds the machine's. Call before generating them.
void check_planned_particles(const Scenario& s);

/// The same for the particles generated so far (after a data-file block is read).
void check_generated_particles(const Scenario& s, int block);

/// Refuses a data file that is not a regular file or is larger than the limit.
void check_data_file(const Scenario& s, int block);

/// Refuses particles whose centre is not finite or beyond 1e100 m (a lattice of huge
/// spacing, a dump's scaled coordinates in a huge box), and those whose radius and density
/// give no positive finite mass (a radius of 1e-200 m, or 1e90 m at 1e100 kg/m^3).
void check_particle_values(const Scenario& s);

/// Refuses a time step that is not positive and finite, an explicit dt above the stable
/// limit (TimeStepChoice::critical_dt), or more than kMaxSteps steps.
void check_time_step(const Scenario& s, const TimeStepChoice& step);

/// "2.5 GB", "812 MB", ... of a byte count.
std::string format_bytes(double bytes);

}  // namespace tdem::scenario
