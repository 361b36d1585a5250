#pragma once
// Particle sources of a [[particles]] block: explicit lists, lattices, random insertion
// (here) and data files (particle_files.hpp). Each appends ParticleSpecs to the scenario.
#include "tdem/scenario/scenario.hpp"

namespace tdem::scenario {

/// Appends the particles of block `block` to s.particles. Throws InputError.
void generate_block_particles(Scenario& s, int block);

/// A particle carrying the block's defaults (material, temperature, velocity, flags).
ParticleSpec block_defaults(const Scenario& s, int block);

}  // namespace tdem::scenario
