#pragma once
// Scenario files (TOML) -> a validated Scenario. Every user mistake throws
// tdem::InputError(file, line, key, message) naming what is accepted (docs/INPUT.md).
#include <string>
#include <string_view>

#include "tdem/scenario/scenario.hpp"

namespace tdem::scenario {

/// Reads, parses and validates a scenario file; data files it names are read relative to
/// the scenario's folder. Generates the particles and checks overlaps and walls.
Scenario load_scenario_file(const std::string& path);

/// The same from text in memory: name is used in messages, base_dir resolves data files.
Scenario load_scenario_text(std::string_view text, const std::string& name,
                            const std::string& base_dir, const LoadLimits& limits = {});

}  // namespace tdem::scenario
