#include "tdem/study/scenario_run.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

#include "tdem/core/archive.hpp"
#include "tdem/core/error.hpp"
#include "tdem/io/run_directory.hpp"
#include "tdem/io/run_log.hpp"
#include "tdem/io/run_observer.hpp"
#include "tdem/scenario/scenario_builder.hpp"
#include "tdem/scenario/scenario_stages.hpp"
#include "tdem/scenario/scenario_writer.hpp"
#include "tdem/study/scenario_check.hpp"
#include "tdem/thermal/effective_conductivity.hpp"

namespace tdem::study {

namespace {

template <int D>
void report_start(io::RunLog& log, const scenario::Scenario& sc,
                  const scenario::TimeStepChoice& step, const std::string& label) {
  const auto& cfg = sc.config;
  log.line(fmt::format("tdem {}: scenario {}", TDEM_VERSION, label));
  std::string length = cfg.stages_given ? fmt::format("{} stages", cfg.stages.size())
                                        : fmt::format("duration {:.6g} s", cfg.simulation.duration);
  log.line(fmt::format("  {}D, {} particles, {} walls, {} materials, {} probes, {}", D,
                       sc.particles.size(), cfg.walls.size(), cfg.materials.size(),
                       cfg.probes.size(), length));
  log.line(
      fmt::format("  time step dt = {:.4g} s ({})", step.dt,
                  step.explicit_dt ? "given in the scenario"
                  : step.limited_by == "hertz"
                      ? fmt::format("limited by the {} collision time / {:.0f}",
                                    step.collision_label(), scenario::kStepsPerCollision)
                      : fmt::format("dt_safety {} x Rayleigh time", cfg.simulation.dt_safety)));
  log.line(
      fmt::format("  Rayleigh time of the smallest particle T_R = {:.4g} s "
                  "(dt_safety x T_R = {:.4g} s)",
                  step.rayleigh_time, step.dt_rayleigh));
  log.line(
      fmt::format("  {} collision time at impact_speed {:.4g} m/s t_c = {:.4g} s "
                  "(t_c / {:.0f} = {:.4g} s)",
                  step.collision_label(), cfg.simulation.impact_speed, step.hertz_time,
                  scenario::kStepsPerCollision, step.dt_hertz));
  if (step.explicit_dt && step.dt > std::min(step.dt_rayleigh, step.dt_hertz))
    log.line(
        fmt::format("  warning: the given dt exceeds both estimates' limit {:.4g} s; "
                    "contacts may be under-resolved",
                    std::min(step.dt_rayleigh, step.dt_hertz)));
  for (const auto& w : sc.warnings) log.line("  warning: " + w);
}

io::RunSchedule make_schedule(const scenario::ScenarioConfig& cfg, const RunOptions& opt) {
  io::RunSchedule s;
  s.snapshot_interval = cfg.output.snapshot_interval;
  s.relax_snapshots_per_decade = cfg.output.relax_snapshots_per_decade;
  s.vtk = cfg.output.vtk;
  s.energy_interval = cfg.output.energy_interval;
  s.probe_interval = cfg.output.probe_interval;
  s.progress_interval = opt.quiet ? 0.0 : cfg.output.progress_interval;
  s.terminal = !opt.plain_progress && isatty(STDERR_FILENO) != 0;
  s.stage_count = static_cast<int>(cfg.stages.size());
  for (const StageConfig& st : cfg.stages)  // the last fill stage's box measures the bed
    if (st.kind == StageKind::fill && st.measure_box) s.measure_box = st.measure_box;
  s.stop = opt.stop;
  s.checkpoint_interval = cfg.output.checkpoint_interval;
  s.checkpoint_steps = cfg.output.checkpoint_steps;
  s.checkpoint_samples = cfg.output.checkpoint_samples;
  s.health = cfg.checks;
  return s;
}

std::vector<io::ProbeSpec> probe_specs(const scenario::ScenarioConfig& cfg) {
  std::vector<io::ProbeSpec> out;
  for (const auto& p : cfg.probes) out.push_back({p.name, p.box, p.point, p.box_min, p.box_max});
  return out;
}

/// The log fit of every probe: over the last relax stage that ran (t since it began,
/// default window its last two decades), else over the whole run (t since it began; the
/// scenario's fit_window applies only when the scenario has no relax stage); with
/// fit_window = "rise", each probe's rising part of that series.
template <int D>
std::vector<io::ProbeSummary> fit_probes(const io::ProbeRecorder& probes,
                                         const io::RunObserver<D>& observer,
                                         const scenario::ScenarioConfig& cfg, double end_time) {
  const int stage = observer.last_relax_stage();
  std::array<double, 2> window = stage >= 0
                                     ? std::array<double, 2>{observer.last_relax_duration() / 100.0,
                                                             observer.last_relax_duration()}
                                     : std::array<double, 2>{0.0, end_time};
  const bool relax_planned = scenario::last_relax_stage(cfg) != nullptr;
  if (cfg.output.fit_rise) return probes.analyse_rise(stage, cfg.output.fit_rise_fractions);
  if (cfg.output.fit_window && (stage >= 0 || !relax_planned)) window = *cfg.output.fit_window;
  return probes.analyse(stage, window[0], window[1]);
}

template <class T>
std::string archive_bytes(const T& value) {
  ArchiveWriter out;
  out(value);
  return out.bytes();
}

template <int D>
void summarize_state(const Simulation<D>& sim, const io::RunObserver<D>& observer,
                     const io::RunSchedule& schedule, io::RunSummary& summary) {
  const EnergyLedger e = sim.ledger();
  summary.steps = sim.step_count();
  summary.time = sim.time();
  summary.thermal_step_limit = sim.thermal_step_limit();
  summary.thermal_substeps = sim.thermal_substeps();
  summary.particle_contacts = sim.stats().particle_contacts;
  summary.wall_contacts = sim.stats().wall_contacts;
  summary.max_overlap_ratio = sim.stats().max_overlap_ratio;
  summary.neighbor_builds = sim.neighbor_list().builds();
  summary.ledger = e;
  summary.initial_energy = sim.initial_energy();
  summary.closure_error = e.total() - sim.initial_energy();
  for (const auto& w : sim.walls) summary.walls.push_back({w.name, w.heat, w.work, w.contacts});
  summary.solid_fraction = solid_fraction(sim, schedule.measure_box);
  summary.coordination = io::coordination_number(sim);
  summary.heat_capacity = 0.0;
  for (double mc : sim.particles.heat_capacity) summary.heat_capacity += mc;
  summary.mass = 0.0;
  for (double m : sim.particles.mass) summary.mass += m;
  std::vector<double> t;
  io::effective_temperatures(sim.particles, t);
  auto& ts = summary.temperature;
  ts.peak = observer.peak_temperature();
  ts.peak_time = observer.peak_time();
  if (!t.empty()) {
    ts.min = *std::min_element(t.begin(), t.end());
    ts.max = *std::max_element(t.begin(), t.end());
    double sum = 0.0;
    for (double x : t) sum += x;
    ts.mean = sum / static_cast<double>(t.size());
  }
  summary.wall_clock = observer.elapsed();
}

/// The vertical effective conductivity of the final network and the diffusivity it
/// implies, with the heat capacity density of the measuring box.
template <int D>
io::ConductivitySummary measure_conductivity(const Simulation<D>& sim,
                                             const io::RunSchedule& schedule) {
  io::ConductivitySummary c;
  c.axis = D - 1;
  if (!sim.params.thermal || !sim.params.contact.conduction || sim.particles.size() == 0) {
    c.note = "no conduction";
    return c;
  }
  try {
    EffectiveConductivityOptions opt;
    opt.axis = D - 1;
    opt.method = ConductivityMethod::slabs;
    const EffectiveConductivityResult r = effective_conductivity(sim, opt);
    c.conductivity = r.conductivity;
    c.length = r.length;
    c.cross_section = r.cross_section;
  } catch (const std::exception& e) {
    c.note = e.what();
    return c;
  }
  // heat capacity per volume (2D: per area) of the bed: the measuring box, else the extent
  const auto& p = sim.particles;
  const MeasureBox<D> box = measure_box(sim, schedule.measure_box);
  const double volume = box.volume();
  double capacity = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (box.contains(p.x[i])) capacity += p.heat_capacity[i];
  if (!(volume > 0.0) || !(capacity > 0.0)) {
    c.note = "the measuring box holds no particle";
    return c;
  }
  c.heat_capacity_density = capacity / volume;
  c.diffusivity = c.conductivity / c.heat_capacity_density;
  c.measured = true;
  return c;
}

template <int D>
void report_end(io::RunObserver<D>& observer, const io::RunSummary& summary,
                const io::ProbeRecorder& probes, const std::string& folder) {
  observer.say(fmt::format("{}: {} steps, t = {:.6g} s, wall clock {} ({:.3g} steps/s)",
                           summary.status, summary.steps, summary.time,
                           io::format_duration(summary.wall_clock),
                           summary.steps / std::max(summary.wall_clock, 1e-9)));
  observer.say(
      fmt::format("  contacts: {} particle-particle, {} particle-wall; solid fraction {:.4f}, "
                  "coordination {:.3f}",
                  summary.particle_contacts, summary.wall_contacts, summary.solid_fraction,
                  summary.coordination));
  observer.say(fmt::format("  energy ledger closure error {:.4g} J (relative {:.3g} of {:.4g} J)",
                           summary.closure_error, summary.relative_closure_error(),
                           summary.energy_scale));
  observer.say(fmt::format(
      "  heat generated: friction {:.6g} J, damping {:.6g} J, plastic {:.6g} J",
      summary.ledger.friction_heat, summary.ledger.damping_heat, summary.ledger.plastic_heat));
  observer.say(fmt::format(
      "  particle temperature: peak {:.6g} K at t = {:.6g} s; at the end mean {:.6g} K, "
      "min {:.6g} K, max {:.6g} K",
      summary.temperature.peak, summary.temperature.peak_time, summary.temperature.mean,
      summary.temperature.min, summary.temperature.max));
  for (const auto& w : summary.walls)
    observer.say(fmt::format("  heat taken up by wall \"{}\": {:.6g} J", w.name, w.heat));
  if (const auto& c = summary.conductivity; c.measured)
    observer.say(
        fmt::format("  effective conductivity of the final network along {}: k_e = {:.4g} {}, "
                    "diffusivity D_e = {:.4g} m^2/s",
                    "xyz"[c.axis], c.conductivity,
                    summary.dimension == 2 ? "W/K (per unit depth)" : "W/(m K)", c.diffusivity));
  for (const auto& p : summary.probes)
    observer.say(fmt::format(
        "  probe \"{}\" ({} particles): rise {:.4g} K, fit dT = {:.4g} ln t {} {:.4g} K "
        "(R^2 = {:.4f}, {} points, window [{:.4g}, {:.4g}] s{}), t_half = {:.4g} s",
        p.name, p.members, p.final_rise, p.fit.slope, p.fit.intercept < 0.0 ? '-' : '+',
        std::abs(p.fit.intercept), p.fit.r_squared, p.fit.points, p.fit_t0, p.fit_t1,
        p.fit_stage.empty() ? " since the run began" : " of stage " + p.fit_stage, p.t_half));
  const bool vtk = !summary.snapshots.empty() && !summary.snapshots.front().vtu.empty();
  observer.say(fmt::format(
      "  outputs: {} snapshots (CSV{}), energy.csv ({} rows), {}summary.json, run.log, "
      "scenario.resolved.toml in {}",
      summary.snapshots.size(), vtk ? ", VTU + particles.pvd, walls.pvd" : "",
      observer.energy().rows(),
      probes.size() > 0 ? fmt::format("probes.csv ({} rows), ", probes.rows()) : "", folder));
}

/// Runs the stages in order; a fill stage with a contact override runs with the
/// overridden material table (and rolling resistance on where it sets rolling_friction >
/// 0), and the scenario's own returns when it ends.
template <int D>
void run_planned_stages(const scenario::ScenarioConfig& cfg, Simulation<D>& sim,
                        StageObserver<D>& observer, StageProgress resumed) {
  for (std::size_t k = static_cast<std::size_t>(resumed.stage); k < cfg.stages.size(); ++k) {
    StageProgress progress;
    progress.stage = static_cast<int>(k);
    if (static_cast<int>(k) == resumed.stage) progress = std::move(resumed);
    const scenario::StageContactOverride* contact =
        k < cfg.stage_contact.size() && cfg.stage_contact[k].any() ? &cfg.stage_contact[k]
                                                                   : nullptr;
    StageResult result;
    bool ok = true;
    if (!contact) {
      ok = run_stage(cfg.stages[k], sim, observer, result, progress);
    } else {
      MaterialTable own = sim.materials;
      const bool rolling = sim.params.contact.rolling_resistance;
      sim.materials = scenario::material_table(cfg, contact);
      if (contact->rolling_friction && *contact->rolling_friction > 0.0)
        sim.params.contact.rolling_resistance = true;
      try {
        ok = run_stage(cfg.stages[k], sim, observer, result, progress);
      } catch (...) {
        sim.materials = own;
        sim.params.contact.rolling_resistance = rolling;
        throw;
      }
      sim.materials = own;
      sim.params.contact.rolling_resistance = rolling;
    }
    if (!ok) break;
  }
}

template <int D>
RunResult run_in(const scenario::Scenario& sc, const RunOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  const auto& cfg = sc.config;
  const bool resuming = !opt.resume.empty();
  io::RunLog log(opt.quiet ? nullptr : &std::cout, opt.prefix);
  const scenario::TimeStepChoice step = scenario::choose_time_step(sc);
  if (!resuming) report_start<D>(log, sc, step, opt.label);

  Simulation<D> sim;
  scenario::build_simulation<D>(sc, step, sim);
  sim.params.threads = opt.threads;
  sim.setup();
  check_thermal_step(sc, step, sim.thermal_step_limit());
  const double thermal_dt = step.dt * cfg.thermal.interval;
  const double limit = sim.thermal_step_limit();
  if (!resuming)
    log.line(fmt::format("  thermal: {}, explicit limit {:.4g} s, thermal step {:.4g} s",
                         sim.params.thermal ? "on" : "off", limit, thermal_dt));

  const io::RunDirectory dir = resuming ? io::RunDirectory::open_existing(opt.out)
                                        : io::RunDirectory::create(opt.out, opt.force);
  if (!resuming) {
    log.line(fmt::format("  writing to {}", dir.path().string()));
    dir.write_file("scenario.resolved.toml", scenario::resolved_scenario_toml(cfg));
  }

  RunResult out;
  out.dir = dir.path();
  io::RunSummary& summary = out.summary;
  summary.scenario = opt.label;
  summary.dimension = D;
  summary.particles = static_cast<long>(sim.particles.size());
  summary.duration =
      cfg.stages_given ? std::numeric_limits<double>::quiet_NaN() : cfg.simulation.duration;
  summary.dt = step.dt;
  summary.dt_limited_by = step.limited_by;
  summary.rayleigh_time = step.rayleigh_time;
  summary.hertz_time = step.hertz_time;
  summary.impact_speed = cfg.simulation.impact_speed;
  summary.energy_scale = io::ledger_magnitude(sim.ledger());  // at the start; see below

  io::ProbeRecorder probes(probe_specs(cfg), D);
  io::RunSchedule schedule = make_schedule(cfg, opt);
  schedule.checkpoints = opt.checkpoints;
  if (opt.checkpoint_interval >= 0.0) schedule.checkpoint_interval = opt.checkpoint_interval;
  CheckpointIdentity identity{TDEM_VERSION, opt.scenario_path, opt.scenario_hash, opt.label,
                              sim.thread_count()};
  schedule.checkpoint_meta = archive_bytes(identity);
  io::RunObserver<D> observer(dir, log, summary, probes, schedule);
  StageProgress progress;
  if (resuming) {
    // the state of the checkpoint replaces what set-up made (the set-up still checks the
    // scenario and sizes the scratch)
    try {
      ArchiveReader in(opt.resume.data(), opt.resume.size());
      std::string identity_bytes;
      in(identity_bytes, progress, sim, observer);
      if (!in.at_end()) throw ArchiveError("checkpoint data has trailing bytes");
    } catch (const ArchiveError& e) {
      throw InputError(opt.out, 0, "--resume",
                       std::string(e.what()) + " (written by another tdem version?)");
    }
    observer.say(fmt::format("resumed from {} at step {}, t = {:.6g} s (stage {}/{})",
                             (dir.path() / "checkpoint.bin").string(), sim.step_count(), sim.time(),
                             progress.stage + 1, cfg.stages.size()));
  }
  int code = kExitOk;
  try {
    if (!resuming) observer.start(sim);
    run_planned_stages(cfg, sim, observer, std::move(progress));
    if (opt.stop && opt.stop()) {
      summary.status = "interrupted";
      summary.message =
          fmt::format("stopped{} at t = {:.6g} s",
                      opt.stop_reason ? " by " + opt.stop_reason() : std::string(), sim.time());
      code = kExitInterrupted;
    }
  } catch (const NumericalError& e) {
    summary.status = "numerical_error";
    summary.message = e.what();
    code = kExitNumerical;
    observer.abort_stage(sim, "numerical error");
  } catch (const OutputError& e) {
    summary.status = "output_error";
    summary.message = e.what();
    code = kExitOutputError;
    observer.abort_stage(sim, "output error");
  }
  // Outputs are written even after a failed write (the disk may have room again for the
  // small ones); a second failure is reported, and earlier files stay as they were.
  auto write_outputs = [&](auto&& write) {
    try {
      write();
    } catch (const OutputError& e) {
      observer.say(std::string("tdem: error: ") + e.what(), true);
      if (code == kExitOk) {
        summary.status = "output_error";
        summary.message = e.what();
        code = kExitOutputError;
      }
    }
  };
  write_outputs([&] { observer.finish(sim); });
  if (code != kExitOk) observer.say("tdem: run stopped: " + summary.message, true);
  if (code != kExitOk && observer.last_checkpoint_step() >= 0)
    observer.say(fmt::format("  the last checkpoint is of step {}: continue with `tdem run "
                             "--resume {}`",
                             observer.last_checkpoint_step(), dir.path().string()),
                 true);

  summarize_state(sim, observer, schedule, summary);
  if (code == kExitOk) summary.conductivity = measure_conductivity(sim, schedule);
  summary.energy_scale = std::max(summary.energy_scale, io::ledger_magnitude(summary.ledger));
  if (probes.size() > 0) summary.probes = fit_probes(probes, observer, cfg, sim.time());
  report_end(observer, summary, probes, dir.path().string());
  write_outputs([&] { dir.write_file("summary.json", io::summary_json(summary)); });
  write_outputs([&] { dir.write_file("run.log", log.text()); });
  out.exit_code = code;
  out.wall_clock =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace

CheckpointIdentity checkpoint_identity(const std::string& payload, const std::string& file) {
  CheckpointIdentity id;
  try {
    ArchiveReader in(payload.data(), payload.size());
    std::string bytes;
    in(bytes);
    ArchiveReader inner(bytes.data(), bytes.size());
    inner(id);
  } catch (const ArchiveError& e) {
    throw InputError(file, 0, "--resume", e.what());
  }
  return id;
}

void check_scenario(const scenario::Scenario& sc) {
  check_scenario_setup(sc);
}

double estimated_cost(const scenario::Scenario& sc) {
  const scenario::TimeStepChoice step = scenario::choose_time_step(sc);
  return static_cast<double>(sc.particles.size()) / std::max(step.dt, 1e-300);
}

RunResult run_scenario(const scenario::Scenario& sc, const RunOptions& opt) {
  if (opt.resume.empty()) io::RunDirectory::check(opt.out, opt.force);
  return sc.config.dimension() == 2 ? run_in<2>(sc, opt) : run_in<3>(sc, opt);
}

}  // namespace tdem::study
