#pragma once
// The scenario loader on a parsed TOML table (internal: includes toml++). Used by the
// loader itself and by studies, which build each variant's table from its base scenario
// and its overrides (src/tdem/study/study_config.cpp).
#include <toml++/toml.h>

#include <string>
#include <string_view>

#include "tdem/scenario/scenario.hpp"

namespace tdem::scenario {

/// Parses TOML text; a syntax error, an empty file or binary data throws InputError.
/// Every node's source names `name`.
toml::table parse_toml_text(std::string_view text, const std::string& name);

/// Reads a whole text file; InputError when it is missing, a folder, unreadable or larger
/// than kMaxScenarioFileBytes. `what` names it in messages ("scenario file").
std::string read_text_file(const std::string& path, const char* what);

/// Validates a scenario table and generates its particles. Messages name each key's own
/// source file (a node's source), else `name`; base_dir resolves data files.
Scenario load_scenario_table(const toml::table& root, const std::string& name,
                             const std::string& base_dir, const LoadLimits& limits = {});

}  // namespace tdem::scenario
