#pragma once
// Subcommands of the `tdem` tool; each registers itself on the CLI11 app and returns the
// exit code through the int it is given.
#include <CLI/CLI.hpp>

namespace tdem::app {

/// `tdem run [SCENARIO.toml] --out DIR [--force] [--no-plots]` (apps/tdem/run_command.cpp)
void add_run_command(CLI::App& app, int& exit_code);
/// `tdem check [SCENARIO.toml]`: the checks of a run, without running
/// (apps/tdem/check_command.cpp)
void add_check_command(CLI::App& app, int& exit_code);
/// `tdem study [STUDY.toml] --out DIR [--force] [--no-plots] [--jobs N]`
/// (apps/tdem/study_command.cpp)
void add_study_command(CLI::App& app, int& exit_code);
/// `tdem validate [--json] [--case NAME]` (apps/tdem/validate_command.cpp)
void add_validate_command(CLI::App& app, int& exit_code);

}  // namespace tdem::app
