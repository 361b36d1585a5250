#include "tdem/io/run_observer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "tdem/core/error.hpp"
#include "tdem/io/checkpoint_file.hpp"
#include "tdem/io/snapshot_csv.hpp"
#include "tdem/sim/probe.hpp"

namespace tdem::io {

namespace {

/// energy.csv is rewritten with each progress report while it is smaller than this [bytes]
constexpr std::size_t kRewriteLimit = 4u << 20;

/// The next due time after t on a schedule with the given spacing [s].
double next_due(double due, double every, double t) {
  due += every;
  return due > t ? due : t + every;
}

/// Same time and step as the last output: nothing new to write.
bool same_state(long step, double time, long last_step, double last_time) {
  return step == last_step && time == last_time;
}

}  // namespace

template <int D>
double coordination_number(const Simulation<D>& sim) {
  long free = 0;
  for (std::size_t i = 0; i < sim.particles.size(); ++i) free += !sim.particles.fixed_motion(i);
  return free > 0 ? 2.0 * static_cast<double>(sim.stats().particle_contacts) / free : 0.0;
}

template <int D>
RunObserver<D>::RunObserver(const RunDirectory& dir, RunLog& log, RunSummary& summary,
                            ProbeRecorder& probes, RunSchedule schedule)
    : m_dir(dir),
      m_log(log),
      m_summary(summary),
      m_probes(probes),
      m_schedule(std::move(schedule)),
      m_progress(log, std::cerr, m_schedule.progress_interval, m_schedule.terminal) {
  if (m_schedule.vtk) m_vtk.emplace(m_dir.path());
}

template <int D>
void RunObserver<D>::say(const std::string& line, bool to_stderr) {
  m_progress.clear();
  if (to_stderr)
    m_log.line(line, std::cerr);
  else
    m_log.line(line);
}

template <int D>
void RunObserver<D>::start(const Simulation<D>& sim) {
  if (m_vtk) {
    std::vector<std::string> names;
    for (int k = 0; k < sim.materials.size(); ++k) names.push_back(sim.materials[k].name);
    m_vtk->set_material_names(std::move(names));
  }
  track_temperature(sim);
  sample_energy(sim, true);
  write_snapshot(sim);
  if (m_schedule.snapshot_interval > 0.0)
    m_next_snapshot = sim.time() + m_schedule.snapshot_interval;
}

template <int D>
void RunObserver<D>::stage_begin(const StageConfig& stage, const Simulation<D>& sim) {
  m_stage = &stage;
  ++m_stage_index;
  m_stage_start = sim.time();
  m_stage_wall = elapsed();
  m_ledger_at_begin = sim.ledger();
  m_stage_steps = 0;
  m_peak_overlap = sim.stats().max_overlap_ratio;
  const bool timed = stage.kind == StageKind::run;
  m_energy_every = m_schedule.energy_interval > 0.0 ? m_schedule.energy_interval
                   : timed                          ? stage.duration / 100.0
                                                    : stage.check_interval;
  m_probe_every = m_schedule.probe_interval > 0.0 ? m_schedule.probe_interval
                  : timed                         ? stage.duration / 200.0
                                                  : stage.check_interval;
  m_next_energy = m_stage_start + m_energy_every;
  m_next_probe = m_stage_start + m_probe_every;
  m_relax_samples = m_relax_grid = 0;
  m_next_relax_snapshot = 0.0;
  if (stage.kind == StageKind::relax) {
    m_last_relax = m_stage_index;
    m_last_relax_duration = stage.duration;
  }
  const std::string label =
      fmt::format("{}/{} {}", m_stage_index + 1, m_schedule.stage_count, stage.name);
  const bool has_duration = stage.kind == StageKind::run || stage.kind == StageKind::relax;
  m_progress.begin_stage(label, has_duration ? stage.duration : 0.0,
                         stage.kind == StageKind::relax ? -1 : sim.step_count());
  std::string what = has_duration ? fmt::format("for {:.6g} s", stage.duration)
                                  : fmt::format("until quiet (below {:.4g} J per particle)",
                                                quiet_threshold(stage, sim));
  if (!has_duration && stage.duration > 0.0)
    what += fmt::format(", at most {:.6g} s", stage.duration);
  say(fmt::format("stage {} ({}) begins at t = {:.6g} s, {}", label, stage_kind_name(stage.kind),
                  sim.time(), what));
  if (m_probes.size() > 0) {
    for (const std::string& w : m_probes.begin_stage<D>(stage.name, sim.particles))
      say("  warning: " + w);
    sample_probes(sim, 0.0);
  }
  sample_energy(sim, true);
  m_loop_wall = elapsed();
}

template <int D>
void RunObserver<D>::stage_resume(const StageConfig& stage, const Simulation<D>& sim) {
  m_stage = &stage;
  const std::string label =
      fmt::format("{}/{} {}", m_stage_index + 1, m_schedule.stage_count, stage.name);
  const bool has_duration = stage.kind == StageKind::run || stage.kind == StageKind::relax;
  m_progress.begin_stage(label, has_duration ? stage.duration : 0.0,
                         stage.kind == StageKind::relax ? -1 : sim.step_count());
  m_checkpoint_wall = elapsed();
  m_checkpoint_step = sim.step_count();
  say(fmt::format("stage {} ({}) resumed at t = {:.6g} s, step {}", label,
                  stage_kind_name(stage.kind), sim.time(), sim.step_count()));
}

template <int D>
bool RunObserver<D>::checkpoint_due(const Simulation<D>& sim) {
  if (!m_schedule.checkpoints) return false;
  ++m_points_since;
  const bool relax = m_stage && m_stage->kind == StageKind::relax;
  const long every = relax ? m_schedule.checkpoint_samples : m_schedule.checkpoint_steps;
  if (every > 0 && m_points_since >= every) return true;
  // the clock is read every 64 steps (a relax sample is costly: every one)
  if (m_schedule.checkpoint_interval <= 0.0 || (!relax && (sim.step_count() & 63) != 0))
    return false;
  return elapsed() - m_checkpoint_wall >= m_schedule.checkpoint_interval;
}

template <int D>
void RunObserver<D>::write_checkpoint(const std::string& name, const Simulation<D>& sim,
                                      const StageProgress& progress) {
  ArchiveWriter out;
  out(m_schedule.checkpoint_meta, progress, sim, *this);
  write_checkpoint_file(m_dir.path() / name, D, out.bytes());
}

template <int D>
void RunObserver<D>::trouble(const StageConfig&, const Simulation<D>& sim,
                             const StageProgress& progress, const HealthDiagnosis& diagnosis) {
  say("tdem: " + diagnosis.message(), true);
  if (!m_schedule.checkpoints) return;
  write_checkpoint("checkpoint.trouble.bin", sim, progress);
  say(fmt::format("  the state at the trouble is in {}; the last good checkpoint{}",
                  (m_dir.path() / "checkpoint.trouble.bin").string(),
                  m_checkpoint_step >= 0
                      ? fmt::format(" (step {}) is checkpoint.bin", m_checkpoint_step)
                      : " was not written yet"),
      true);
}

template <int D>
void RunObserver<D>::checkpoint(const StageConfig&, const Simulation<D>& sim,
                                const StageProgress& progress) {
  if (!m_schedule.checkpoints) return;
  write_checkpoint("checkpoint.bin", sim, progress);
  m_points_since = 0;
  m_checkpoint_wall = elapsed();
  m_checkpoint_step = sim.step_count();
  ++m_checkpoints;
}

template <int D>
void RunObserver<D>::after_step(const StageConfig& stage, const Simulation<D>& sim) {
  ++m_stage_steps;
  m_peak_overlap = std::max(m_peak_overlap, sim.stats().max_overlap_ratio);
  const double t = sim.time();
  if (t >= m_next_energy) {
    sample_energy(sim, true);
    m_next_energy = next_due(m_next_energy, m_energy_every, t);
  }
  if (m_probes.size() > 0 && t >= m_next_probe) {
    sample_probes(sim, t - m_stage_start);
    m_next_probe = next_due(m_next_probe, m_probe_every, t);
  }
  maybe_snapshot(sim);
  if ((m_stage_steps & 15) == 0 && m_progress.due()) {
    double done = -1.0;
    if (stage.kind == StageKind::run && stage.duration > 0.0)
      done = std::clamp((t - m_stage_start) / stage.duration, 0.0, 1.0);
    report(stage, sim, done);
  }
}

template <int D>
void RunObserver<D>::relax_sample(const StageConfig& stage, const Simulation<D>& sim,
                                  double stage_time) {
  if (m_relax_grid == 0 && stage_time > 0.0)  // the first sample fixes the stage's grid
    m_relax_grid = static_cast<long>(log_time_grid(std::min(stage_time, stage.duration),
                                                   stage.duration, stage.samples_per_decade)
                                         .size());
  ++m_relax_samples;
  sample_energy(sim, true);
  if (m_probes.size() > 0) sample_probes(sim, stage_time);
  // snapshots on a log grid of stage time (the positions are frozen; heat moves)
  const double per_decade = m_schedule.relax_snapshots_per_decade;
  if (per_decade > 0.0 && stage_time >= m_next_relax_snapshot && stage_time < stage.duration) {
    write_snapshot(sim);
    const double k = std::floor(per_decade * std::log10(stage_time) + 1e-9) + 1.0;
    m_next_relax_snapshot = std::pow(10.0, k / per_decade);
  }
  if (m_progress.due())
    report(stage, sim,
           m_relax_grid > 0 ? std::min(1.0, static_cast<double>(m_relax_samples) / m_relax_grid)
                            : -1.0);
}

template <int D>
void RunObserver<D>::stage_end(const StageConfig& stage, const Simulation<D>& sim,
                               const StageResult& result) {
  const double loop_clock = elapsed() - m_loop_wall;
  sample_energy(sim, false);
  if (m_probes.size() > 0 &&
      !(m_probes.last_stage() == m_stage_index && m_probes.last_time() == sim.time()))
    sample_probes(sim, sim.time() - m_stage_start);
  write_snapshot(sim);
  StageSummary st;
  st.result = result;
  st.solid_fraction = solid_fraction(sim, m_schedule.measure_box);
  st.coordination = coordination_number(sim);
  st.peak_overlap_ratio = std::max(m_peak_overlap, sim.stats().max_overlap_ratio);
  st.wall_clock = elapsed() - m_stage_wall;
  st.loop_clock = loop_clock;
  temperature_stats(sim, st);
  m_summary.stages.push_back(st);
  std::string line = fmt::format(
      "stage {} ended at t = {:.6g} s ({}): {} {} in {}; friction heat {:.4g} J, damping heat "
      "{:.4g} J, plastic heat {:.4g} J",
      stage.name, result.end_time, result.end_reason, result.steps,
      stage.kind == StageKind::relax ? "solver steps" : "steps", format_duration(st.wall_clock),
      result.friction_heat, result.damping_heat, result.plastic_heat);
  if (stage.kind == StageKind::impact)
    line += fmt::format(", hammer peak force {:.4g} N", result.hammer_peak_force);
  if (stage.kind == StageKind::relax)
    line += fmt::format(", {} CG iterations, {} re-equilibrations", result.solver_iterations,
                        result.reequilibrations);
  line += fmt::format("; solid fraction {:.4f}, coordination {:.3f}, peak overlap {:.3g} R",
                      st.solid_fraction, st.coordination, st.peak_overlap_ratio);
  say(line);
  write_tables();
  m_stage = nullptr;
}

template <int D>
void RunObserver<D>::abort_stage(const Simulation<D>& sim, const std::string& reason) {
  if (!m_stage) return;
  StageSummary st;
  StageResult& r = st.result;
  r.name = m_stage->name;
  r.kind = m_stage->kind;
  r.start_time = m_stage_start;
  r.end_time = sim.time();
  r.steps = m_stage_steps;
  r.end_reason = reason;
  const EnergyLedger now = sim.ledger();
  r.friction_heat = now.friction_heat - m_ledger_at_begin.friction_heat;
  r.damping_heat = now.damping_heat - m_ledger_at_begin.damping_heat;
  r.plastic_heat = now.plastic_heat - m_ledger_at_begin.plastic_heat;
  r.closure_error = sim.closure_error();
  st.solid_fraction = solid_fraction(sim, m_schedule.measure_box);
  st.coordination = coordination_number(sim);
  st.peak_overlap_ratio = m_peak_overlap;
  st.loop_clock = elapsed() - m_loop_wall;
  st.wall_clock = elapsed() - m_stage_wall;
  temperature_stats(sim, st);
  m_summary.stages.push_back(st);
  m_stage = nullptr;
}

template <int D>
void RunObserver<D>::finish(const Simulation<D>& sim) {
  m_progress.clear();
  track_temperature(sim);
  sample_energy(sim, false);
  write_snapshot(sim);
  write_tables();
}

template <int D>
void RunObserver<D>::sample_energy(const Simulation<D>& sim, bool check) {
  if (same_state(sim.step_count(), sim.time(), m_energy_step, m_energy_time)) return;
  const EnergyLedger e = sim.ledger();
  m_energy.add(sim.time(), e, sim.initial_energy());
  m_energy_step = sim.step_count();
  m_energy_time = sim.time();
  track_temperature(sim);
  if (check && !std::isfinite(e.total()))
    throw NumericalError(
        fmt::format("the energy ledger is not finite at t = {:.6g} s (step "
                    "{}): the state has blown up",
                    sim.time(), sim.step_count()));
}

template <int D>
void RunObserver<D>::sample_probes(const Simulation<D>& sim, double stage_time) {
  m_probes.sample<D>(sim.time(), stage_time, sim.particles);
}

template <int D>
void RunObserver<D>::maybe_snapshot(const Simulation<D>& sim) {
  if (m_schedule.snapshot_interval <= 0.0 || sim.time() < m_next_snapshot) return;
  write_snapshot(sim);
  m_next_snapshot = next_due(m_next_snapshot, m_schedule.snapshot_interval, sim.time());
}

template <int D>
void RunObserver<D>::write_snapshot(const Simulation<D>& sim) {
  if (same_state(sim.step_count(), sim.time(), m_snapshot_step, m_snapshot_time)) return;
  const std::string name = snapshot_name(static_cast<long>(m_summary.snapshots.size()));
  write_snapshot_csv_file<D>(sim, m_dir.path() / name);
  std::string vtu;
  if (m_vtk) vtu = m_vtk->write(sim.time(), sim.particles, sim.walls, sim.thread_count());
  m_summary.snapshots.push_back({name, sim.step_count(), sim.time(), vtu});
  m_snapshot_step = sim.step_count();
  m_snapshot_time = sim.time();
  m_dir.write_file("energy.csv", m_energy.text());
}

template <int D>
void RunObserver<D>::track_temperature(const Simulation<D>& sim) {
  effective_temperatures(sim.particles, m_scratch);
  for (double t : m_scratch)
    if (t > m_peak_temperature) {
      m_peak_temperature = t;
      m_peak_time = sim.time();
    }
}

template <int D>
void RunObserver<D>::temperature_stats(const Simulation<D>& sim, StageSummary& st) {
  const EnergyLedger e = sim.ledger();
  st.elastic = e.elastic;
  st.dissipated = e.dissipated;
  effective_temperatures(sim.particles, m_scratch);
  if (m_scratch.empty()) return;
  double sum = 0.0, capacity = 0.0, top = m_scratch.front();
  for (std::size_t i = 0; i < m_scratch.size(); ++i) {
    sum += sim.particles.heat_capacity[i] * m_scratch[i];
    capacity += sim.particles.heat_capacity[i];
    top = std::max(top, m_scratch[i]);
  }
  st.mean_temperature = capacity > 0.0 ? sum / capacity : 0.0;
  st.max_temperature = top;
}

template <int D>
void RunObserver<D>::report(const StageConfig& stage, const Simulation<D>& sim, double done) {
  std::string extra;
  if (stage.kind == StageKind::fill || stage.kind == StageKind::impact)
    extra = fmt::format("KE {:.3g} J per particle (quiet below {:.3g})",
                        kinetic_energy_per_particle(sim), quiet_threshold(stage, sim));
  if (stage.kind == StageKind::impact)
    for (const auto& w : sim.walls)
      if (w.name == stage.hammer)
        extra += fmt::format(", hammer {:.4g} m/s towards the bed", dot(w.velocity, w.normal));
  const bool relax = stage.kind == StageKind::relax;
  m_progress.report(sim.time(), sim.time() - m_stage_start, relax ? -1 : sim.step_count(), done,
                    extra);
  if (m_energy.text().size() < kRewriteLimit) m_dir.write_file("energy.csv", m_energy.text());
}

template <int D>
void RunObserver<D>::write_tables() const {
  m_dir.write_file("energy.csv", m_energy.text());
  if (m_probes.size() > 0) m_dir.write_file("probes.csv", m_probes.csv());
}

template double coordination_number<2>(const Simulation<2>&);
template double coordination_number<3>(const Simulation<3>&);
template class RunObserver<2>;
template class RunObserver<3>;

}  // namespace tdem::io
