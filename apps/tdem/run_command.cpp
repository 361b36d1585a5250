// `tdem run [SCENARIO.toml] --out DIR [--force]`: load and validate a scenario, choose the
// time step, run it for its duration and write the run folder (docs/INPUT.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "tdem/core/error.hpp"
#include "tdem/io/energy_csv.hpp"
#include "tdem/io/run_directory.hpp"
#include "tdem/io/run_log.hpp"
#include "tdem/io/run_summary.hpp"
#include "tdem/io/snapshot_csv.hpp"
#include "tdem/scenario/default_scenario.hpp"
#include "tdem/scenario/scenario_builder.hpp"
#include "tdem/scenario/scenario_loader.hpp"
#include "tdem/scenario/scenario_writer.hpp"

namespace tdem::app {

namespace {

struct RunOptions {
  std::string scenario;  // empty: the embedded default
  std::string out;
  bool force = false;
};

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) {
  g_stop_signal = sig;
}

/// Catches SIGINT/SIGTERM while it lives, so the run can write its outputs and stop.
class StopSignalGuard {
 public:
  StopSignalGuard() {
    g_stop_signal = 0;
    m_int = std::signal(SIGINT, on_stop_signal);
    m_term = std::signal(SIGTERM, on_stop_signal);
  }
  ~StopSignalGuard() {
    std::signal(SIGINT, m_int);
    std::signal(SIGTERM, m_term);
  }
  StopSignalGuard(const StopSignalGuard&) = delete;
  StopSignalGuard& operator=(const StopSignalGuard&) = delete;

 private:
  void (*m_int)(int);
  void (*m_term)(int);
};

/// energy.csv is rewritten with each progress line while it is smaller than this [bytes]
constexpr std::size_t kEnergyRewriteLimit = 4u << 20;

/// Steps between samples for an interval [s] (at least one).
long every(double interval, double dt) {
  return std::max(1L, static_cast<long>(std::llround(interval / dt)));
}

template <int D>
void report_start(io::RunLog& log, const scenario::Scenario& sc,
                  const scenario::TimeStepChoice& step, const std::string& label) {
  const auto& cfg = sc.config;
  log.line(fmt::format("tdem {}: scenario {}", TDEM_VERSION, label));
  log.line(fmt::format("  {}D, {} particles, {} walls, {} materials, duration {:.6g} s", D,
                       sc.particles.size(), cfg.walls.size(), cfg.materials.size(),
                       cfg.simulation.duration));
  log.line(
      fmt::format("  time step dt = {:.4g} s ({})", step.dt,
                  step.explicit_dt ? "given in the scenario"
                  : step.limited_by == "hertz"
                      ? fmt::format("limited by the Hertz collision time / {:.0f}",
                                    scenario::kStepsPerCollision)
                      : fmt::format("dt_safety {} x Rayleigh time", cfg.simulation.dt_safety)));
  log.line(
      fmt::format("  Rayleigh time of the smallest particle T_R = {:.4g} s "
                  "(dt_safety x T_R = {:.4g} s)",
                  step.rayleigh_time, step.dt_rayleigh));
  log.line(fmt::format(
      "  Hertz collision time at impact_speed {:.4g} m/s t_c = {:.4g} s "
      "(t_c / {:.0f} = {:.4g} s)",
      cfg.simulation.impact_speed, step.hertz_time, scenario::kStepsPerCollision, step.dt_hertz));
  if (step.explicit_dt && step.dt > std::min(step.dt_rayleigh, step.dt_hertz))
    log.line(
        fmt::format("  warning: the given dt exceeds both estimates' limit {:.4g} s; "
                    "contacts may be under-resolved",
                    std::min(step.dt_rayleigh, step.dt_hertz)));
  for (const auto& w : sc.warnings) log.line("  warning: " + w);
}

template <int D>
int run_scenario(const scenario::Scenario& sc, const RunOptions& opt, const std::string& label) {
  const auto& cfg = sc.config;
  io::RunLog log(&std::cout);
  const scenario::TimeStepChoice step = scenario::choose_time_step(sc);
  report_start<D>(log, sc, step, label);

  Simulation<D> sim;
  scenario::build_simulation<D>(sc, step, sim);
  sim.setup();
  const double thermal_dt = step.dt * cfg.thermal.interval;
  const double limit = sim.thermal_step_limit();
  if (sim.params.thermal && thermal_dt > limit && !sim.params.thermal_substep)
    throw InputError(
        cfg.file, 0, "thermal.interval",
        fmt::format("the thermal step dt x interval = {:.4g} s exceeds the explicit "
                    "stability limit min(m c / sum H) = {:.4g} s of the initial "
                    "contacts; lower thermal.interval (at most {}) or dt, or set "
                    "thermal.substep = true",
                    thermal_dt, limit, std::max(0L, static_cast<long>(limit / step.dt))));
  log.line(fmt::format("  thermal: {}, explicit limit {:.4g} s, thermal step {:.4g} s",
                       sim.params.thermal ? "on" : "off", limit, thermal_dt));

  const double duration = cfg.simulation.duration;
  const long n_steps = std::max(1L, static_cast<long>(std::ceil(duration / step.dt - 1e-9)));
  const double energy_interval =
      cfg.output.energy_interval > 0.0 ? cfg.output.energy_interval : duration / 100.0;
  const long energy_every = every(energy_interval, step.dt);
  const long snapshot_every =
      cfg.output.snapshot_interval > 0.0 ? every(cfg.output.snapshot_interval, step.dt) : 0;

  const io::RunDirectory dir = io::RunDirectory::create(opt.out, opt.force);
  log.line(fmt::format("  {} steps; writing to {}", n_steps, dir.path().string()));
  dir.write_file("scenario.resolved.toml", scenario::resolved_scenario_toml(cfg));

  io::RunSummary summary;
  summary.scenario = label;
  summary.dimension = D;
  summary.particles = static_cast<long>(sim.particles.size());
  summary.duration = duration;
  summary.dt = step.dt;
  summary.dt_limited_by = step.limited_by;
  summary.rayleigh_time = step.rayleigh_time;
  summary.hertz_time = step.hertz_time;
  summary.impact_speed = cfg.simulation.impact_speed;
  const double initial_magnitude = io::ledger_magnitude(sim.ledger());

  io::EnergyCsv energy;
  long last_energy_step = -1;
  auto sample_energy = [&] {
    if (last_energy_step == sim.step_count()) return;
    const EnergyLedger e = sim.ledger();
    energy.add(sim.time(), e, sim.initial_energy());
    last_energy_step = sim.step_count();
    if (!std::isfinite(e.total()))
      throw NumericalError(
          fmt::format("the energy ledger is not finite at t = {:.6g} s (step "
                      "{}): the state has blown up",
                      sim.time(), sim.step_count()));
  };
  auto write_snapshot = [&] {
    const std::string name = io::snapshot_name(static_cast<long>(summary.snapshots.size()));
    dir.write_file(name, io::snapshot_csv<D>(sim));
    summary.snapshots.push_back({name, sim.step_count(), sim.time()});
    dir.write_file("energy.csv", energy.text());
  };

  sample_energy();
  write_snapshot();
  io::ProgressMeter progress(cfg.output.progress_interval, duration);
  int code = kExitOk;
  {
    StopSignalGuard guard;
    try {
      for (long k = 1; k <= n_steps; ++k) {
        sim.step();
        if (k % energy_every == 0) sample_energy();
        if (snapshot_every > 0 && k % snapshot_every == 0 && k != n_steps) write_snapshot();
        if (g_stop_signal) {
          summary.status = "interrupted";
          summary.message = fmt::format("stopped by signal {} at t = {:.6g} s",
                                        static_cast<int>(g_stop_signal), sim.time());
          code = kExitInterrupted;
          break;
        }
        if (k % 16 == 0) {
          if (const std::string line = progress.update(sim.time(), k); !line.empty()) {
            log.line(line, std::cerr);
            // keep energy.csv current while rewriting it is cheap
            if (energy.text().size() < kEnergyRewriteLimit)
              dir.write_file("energy.csv", energy.text());
          }
        }
      }
      sample_energy();
    } catch (const NumericalError& e) {
      summary.status = "numerical_error";
      summary.message = e.what();
      code = kExitNumerical;
    }
  }
  if (code != kExitOk) log.line("tdem: run stopped: " + summary.message, std::cerr);
  write_snapshot();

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
  summary.energy_scale = std::max(initial_magnitude, io::ledger_magnitude(e));
  for (const auto& w : sim.walls) summary.walls.push_back({w.name, w.heat, w.work, w.contacts});
  summary.wall_clock = progress.elapsed();

  log.line(fmt::format("{}: {} steps, t = {:.6g} s, wall clock {} ({:.3g} steps/s)", summary.status,
                       summary.steps, summary.time, io::format_duration(summary.wall_clock),
                       summary.steps / std::max(summary.wall_clock, 1e-9)));
  log.line(fmt::format("  contacts: {} particle-particle, {} particle-wall",
                       summary.particle_contacts, summary.wall_contacts));
  log.line(fmt::format("  energy ledger closure error {:.4g} J (relative {:.3g} of {:.4g} J)",
                       summary.closure_error, summary.relative_closure_error(),
                       summary.energy_scale));
  log.line(fmt::format("  heat generated: friction {:.6g} J, damping {:.6g} J", e.friction_heat,
                       e.damping_heat));
  for (const auto& w : summary.walls)
    log.line(fmt::format("  heat taken up by wall \"{}\": {:.6g} J", w.name, w.heat));
  log.line(
      fmt::format("  outputs: {} snapshots, energy.csv ({} rows), summary.json, run.log, "
                  "scenario.resolved.toml in {}",
                  summary.snapshots.size(), energy.rows(), dir.path().string()));
  dir.write_file("energy.csv", energy.text());
  dir.write_file("summary.json", io::summary_json(summary));
  dir.write_file("run.log", log.text());
  return code;
}

int run(const RunOptions& opt) {
  io::RunDirectory::check(opt.out, opt.force);
  scenario::Scenario sc;
  std::string label;
  if (opt.scenario.empty()) {
    label = std::string(scenario::kDefaultScenarioName);
    sc = scenario::load_scenario_text(scenario::default_scenario_toml(), label, ".");
  } else {
    label = opt.scenario;
    sc = scenario::load_scenario_file(opt.scenario);
  }
  return sc.config.dimension() == 2 ? run_scenario<2>(sc, opt, label)
                                    : run_scenario<3>(sc, opt, label);
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand(
      "run", "Run a scenario (the embedded default when no file is given) into a run folder");
  sub->add_option("scenario", opt->scenario, "scenario file (TOML, see docs/INPUT.md)");
  sub->add_option("--out", opt->out, "run folder to create for the outputs")->required();
  sub->add_flag("--force", opt->force,
                "reuse an existing folder, replacing the outputs of an earlier run");
  sub->callback([opt, &exit_code] { exit_code = run(*opt); });
}

}  // namespace tdem::app
