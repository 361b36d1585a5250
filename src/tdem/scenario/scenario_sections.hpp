#pragma once
// Readers of the [[particles]] and [[region]] sections (internal to the loader).
#include <string>

#include "tdem/scenario/scenario.hpp"
#include "tdem/scenario/toml_reader.hpp"

namespace tdem::scenario {

/// Reads one [[particles]] block; materials and walls of cfg are already known.
ParticleBlockConfig read_particle_block(TableReader& r, const ScenarioConfig& cfg);

/// Reads one [[region]] block.
RegionConfig read_region(TableReader& r, const ScenarioConfig& cfg);

/// Names of materials and walls: letters, digits, '_', '-', '.' (they end up in CSV files).
bool is_plain_name(const std::string& name);

/// Fails unless the material is defined; lists the defined ones.
void require_material(TableReader& r, const ScenarioConfig& cfg, const char* key,
                      const std::string& name);

}  // namespace tdem::scenario
