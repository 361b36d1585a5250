#pragma once
// Readers of the [[stage]] and [[probe]] sections (internal to the loader), and helpers the
// writer and the loader share.
#include <string>
#include <vector>

#include "tdem/scenario/scenario.hpp"
#include "tdem/scenario/toml_reader.hpp"

namespace tdem::scenario {

/// Reads one [[stage]] block; walls, thermal settings and the earlier stages of cfg are
/// already known.
/// A fill stage's friction and rolling_friction go to `contact`.
StageConfig read_stage(TableReader& r, const ScenarioConfig& cfg, StageContactOverride& contact);

/// Reads one [[probe]] block; the earlier probes of cfg are already known.
ProbeConfig read_probe(TableReader& r, const ScenarioConfig& cfg);

/// The single stage of a scenario without [[stage]] blocks: "run" for `duration` [s].
StageConfig implicit_run_stage(double duration);

/// "fill", "impact", "relax" or "run".
const char* stage_type_name(StageKind kind);

/// Simulated time the coupled stages are known to take: run durations plus the time caps of
/// fill and impact stages [s] (0 when nothing is known). Bounds the output intervals.
double coupled_time(const ScenarioConfig& cfg);

/// The last relax stage, or nullptr.
const StageConfig* last_relax_stage(const ScenarioConfig& cfg);

}  // namespace tdem::scenario
