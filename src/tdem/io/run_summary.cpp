#include "tdem/io/run_summary.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "tdem/io/ledger_fields.hpp"

namespace tdem::io {

double ledger_magnitude(const EnergyLedger& e) {
  double s = 0.0;
  for (const auto& [name, member] : kLedgerFields) {
    if (is_breakdown_field(member)) continue;
    s += std::abs(e.*member);
  }
  return s;
}

namespace {
nlohmann::ordered_json number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}
}  // namespace

std::string summary_json(const RunSummary& s) {
  nlohmann::ordered_json j;
  j["status"] = s.status;
  j["message"] = s.message;
  j["scenario"] = s.scenario;
  j["dimension"] = s.dimension;
  j["particles"] = s.particles;
  j["steps"] = s.steps;
  j["time"] = number(s.time);
  j["duration"] = number(s.duration);
  j["dt"] = number(s.dt);
  j["dt_limited_by"] = s.dt_limited_by;
  j["rayleigh_time"] = number(s.rayleigh_time);
  j["hertz_time"] = number(s.hertz_time);
  j["impact_speed"] = number(s.impact_speed);
  j["thermal_step_limit"] = number(s.thermal_step_limit);
  j["thermal_substeps"] = s.thermal_substeps;
  j["contacts"] = {{"particle", s.particle_contacts},
                   {"wall", s.wall_contacts},
                   {"max_overlap_ratio", number(s.max_overlap_ratio)}};
  j["neighbor_builds"] = s.neighbor_builds;
  nlohmann::ordered_json ledger;
  for (const auto& [name, member] : kLedgerFields) ledger[name] = number(s.ledger.*member);
  ledger["mechanical"] = number(s.ledger.mechanical());
  ledger["total"] = number(s.ledger.total());
  j["ledger"] = ledger;
  j["initial_energy"] = number(s.initial_energy);
  j["closure_error"] = number(s.closure_error);
  j["energy_scale"] = number(s.energy_scale);
  j["relative_closure_error"] = number(s.relative_closure_error());
  j["heat_generated"] = {{"friction", number(s.ledger.friction_heat)},
                         {"damping", number(s.ledger.damping_heat)}};
  nlohmann::ordered_json walls = nlohmann::ordered_json::array();
  for (const auto& w : s.walls)
    walls.push_back({{"name", w.name},
                     {"heat", number(w.heat)},
                     {"work", number(w.work)},
                     {"contacts", w.contacts}});
  j["walls"] = walls;
  nlohmann::ordered_json snaps = nlohmann::ordered_json::array();
  for (const auto& r : s.snapshots)
    snaps.push_back({{"file", r.file}, {"step", r.step}, {"time", number(r.time)}});
  j["snapshots"] = snaps;
  j["wall_clock"] = number(s.wall_clock);
  return j.dump(2) + "\n";
}

}  // namespace tdem::io
