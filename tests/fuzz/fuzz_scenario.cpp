// libFuzzer target of the scenario loader (docs/RELIABILITY.md, "Fuzzing"): every input is
// loaded as a scenario file from memory (TOML parse, every value and range, particles,
// overlaps, walls, the explicit time-step limit) and, when valid, built into its
// Simulation and set up with the thermal stability check, exactly as `tdem check` does;
// no step is run and nothing is written. An InputError is the expected answer to a bad
// input; any other exception, a crash, a sanitizer report, a leak or a timeout is a bug.
// Built only with -DTDEM_FUZZ=ON (clang); scripts/fuzz.sh builds and runs it.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tdem/core/error.hpp"
#include "tdem/scenario/scenario_loader.hpp"
#include "tdem/study/scenario_check.hpp"

namespace {

/// Largest input tried [bytes]: a scenario is a few kB; longer inputs only slow the search.
constexpr std::size_t kMaxInputBytes = 64 * 1024;

/// Bounds that keep every input to a fraction of a second and a few MB.
tdem::scenario::LoadLimits fuzz_limits() {
  tdem::scenario::LoadLimits limits;
  limits.max_particles = 2000;
  limits.check_memory = false;              // the machine's memory is not the question here
  limits.max_data_file_bytes = 1ULL << 20;  // data files it may name (examples/, /etc/...)
  limits.max_insertion_trials = 200'000;
  return limits;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxInputBytes) return -1;  // -1: not added to the corpus
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  static const tdem::scenario::LoadLimits limits = fuzz_limits();
  try {
    // relative data-file paths resolve against examples/, where real scenarios live
    const tdem::scenario::Scenario sc =
        tdem::scenario::load_scenario_text(text, "fuzz.toml", TDEM_SOURCE_DIR "/examples", limits);
    tdem::study::check_scenario_setup(sc);
  } catch (const tdem::InputError&) {
    // the documented answer to bad input (exit code 2)
  }
  return 0;
}
