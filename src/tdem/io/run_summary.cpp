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

nlohmann::ordered_json stage_json(const StageSummary& st) {
  const StageResult& r = st.result;
  return {{"name", r.name},
          {"kind", stage_kind_name(r.kind)},
          {"start_time", number(r.start_time)},
          {"end_time", number(r.end_time)},
          {"steps", r.steps},
          {"solver_iterations", r.solver_iterations},
          {"end_reason", r.end_reason},
          {"friction_heat", number(r.friction_heat)},
          {"damping_heat", number(r.damping_heat)},
          {"plastic_heat", number(r.plastic_heat)},
          {"hammer_peak_force", number(r.hammer_peak_force)},
          {"closure_error", number(r.closure_error)},
          {"reequilibrations", r.reequilibrations},
          {"solid_fraction", number(st.solid_fraction)},
          {"coordination", number(st.coordination)},
          {"peak_overlap_ratio", number(st.peak_overlap_ratio)},
          {"elastic", number(st.elastic)},
          {"dissipated", number(st.dissipated)},
          {"mean_temperature", number(st.mean_temperature)},
          {"max_temperature", number(st.max_temperature)},
          {"wall_clock", number(st.wall_clock)},
          {"loop_clock", number(st.loop_clock)}};
}

nlohmann::ordered_json probe_json(const ProbeSummary& p) {
  nlohmann::ordered_json position = nlohmann::ordered_json::array();
  for (double x : p.position) position.push_back(number(x));
  return {{"name", p.name},
          {"kind", p.kind},
          {"position", position},
          {"members", p.members},
          {"fit_stage", p.fit_stage},
          {"fit_window", {number(p.fit_t0), number(p.fit_t1)}},
          {"A", number(p.fit.slope)},
          {"B", number(p.fit.intercept)},
          {"R2", number(p.fit.r_squared)},
          {"n", p.fit.points},
          {"t_half_s", number(p.t_half)},
          {"initial_temperature", number(p.initial_temperature)},
          {"final_rise", number(p.final_rise)}};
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
  j["heat_generated"] = {
      {"friction", number(s.ledger.friction_heat)},
      {"damping", number(s.ledger.damping_heat)},
      {"plastic", number(s.ledger.plastic_heat)},
      {"total", number(s.ledger.friction_heat + s.ledger.damping_heat + s.ledger.plastic_heat)}};
  j["solid_fraction"] = number(s.solid_fraction);
  j["coordination"] = number(s.coordination);
  j["heat_capacity"] = number(s.heat_capacity);
  j["mass"] = number(s.mass);
  {
    const ConductivitySummary& c = s.conductivity;
    nlohmann::ordered_json k;
    k["measured"] = c.measured;
    if (!c.note.empty()) k["note"] = c.note;
    k["axis"] = c.axis;
    k["conductivity"] = number(c.conductivity);
    k["unit"] = s.dimension == 2 ? "W/K (2D: per unit depth)" : "W/(m K)";
    k["heat_capacity_density"] = number(c.heat_capacity_density);
    k["diffusivity"] = number(c.diffusivity);
    k["length"] = number(c.length);
    k["cross_section"] = number(c.cross_section);
    j["effective_conductivity"] = k;
  }
  j["temperature"] = {{"peak", number(s.temperature.peak)},
                      {"peak_time", number(s.temperature.peak_time)},
                      {"mean", number(s.temperature.mean)},
                      {"min", number(s.temperature.min)},
                      {"max", number(s.temperature.max)}};
  nlohmann::ordered_json walls = nlohmann::ordered_json::array();
  for (const auto& w : s.walls)
    walls.push_back({{"name", w.name},
                     {"heat", number(w.heat)},
                     {"work", number(w.work)},
                     {"contacts", w.contacts}});
  j["walls"] = walls;
  nlohmann::ordered_json stages = nlohmann::ordered_json::array();
  for (const auto& st : s.stages) stages.push_back(stage_json(st));
  j["stages"] = stages;
  nlohmann::ordered_json probes = nlohmann::ordered_json::array();
  for (const auto& p : s.probes) probes.push_back(probe_json(p));
  j["probes"] = probes;
  nlohmann::ordered_json snaps = nlohmann::ordered_json::array();
  for (const auto& r : s.snapshots)
    snaps.push_back({{"file", r.file}, {"step", r.step}, {"time", number(r.time)}, {"vtu", r.vtu}});
  j["snapshots"] = snaps;
  j["wall_clock"] = number(s.wall_clock);
  return j.dump(2) + "\n";
}

}  // namespace tdem::io
