// The `tdem` command-line tool. Exit codes are documented in docs/INPUT.md.
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "tdem/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"thermodem: thermo-mechanical DEM for high-velocity compaction", "tdem"};
  app.set_version_flag("--version", std::string("tdem ") + TDEM_VERSION);
  app.require_subcommand(1);
  int exit_code = tdem::kExitOk;
  tdem::app::add_run_command(app, exit_code);
  tdem::app::add_check_command(app, exit_code);
  tdem::app::add_study_command(app, exit_code);
  tdem::app::add_validate_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : tdem::kExitInputError;
  } catch (const tdem::InputError& e) {
    std::cerr << "tdem: error: " << e.what() << "\n";
    return tdem::kExitInputError;
  } catch (const tdem::NumericalError& e) {
    std::cerr << "tdem: numerical error: " << e.what() << "\n";
    return tdem::kExitNumerical;
  } catch (const tdem::OutputError& e) {
    std::cerr << "tdem: error: " << e.what() << "\n";
    return tdem::kExitOutputError;
  } catch (const std::exception& e) {
    std::cerr << "tdem: internal error: " << e.what() << "\n";
    return tdem::kExitFailure;
  }
  return exit_code;
}
