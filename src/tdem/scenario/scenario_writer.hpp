#pragma once
// ScenarioConfig -> TOML text with every default filled in (scenario.resolved.toml). The
// text loads back to the same configuration; data-file paths are written absolute.
#include <string>

#include "tdem/scenario/scenario.hpp"

namespace tdem::scenario {

std::string resolved_scenario_toml(const ScenarioConfig& cfg);

}  // namespace tdem::scenario
