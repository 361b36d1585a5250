#pragma once
// The scenario `tdem run` uses when it is given no file. Swappable: callers only see the
// TOML text and its display name.
#include <string_view>

namespace tdem::scenario {

/// TOML text of the embedded default scenario.
std::string_view default_scenario_toml();

/// Name used for it in messages and outputs.
inline constexpr std::string_view kDefaultScenarioName = "<default scenario>";

}  // namespace tdem::scenario
