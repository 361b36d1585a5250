// `tdem run [SCENARIO.toml] --out DIR [--force]`: load and validate a scenario, choose the
// time step, run its stages (run_stages with an io::RunObserver) and write the run folder
// (docs/INPUT.md).
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "tdem/core/error.hpp"
#include "tdem/io/run_directory.hpp"
#include "tdem/io/run_log.hpp"
#include "tdem/io/run_observer.hpp"
#include "tdem/io/run_summary.hpp"
#include "tdem/scenario/default_scenario.hpp"
#include "tdem/scenario/scenario_builder.hpp"
#include "tdem/scenario/scenario_loader.hpp"
#include "tdem/scenario/scenario_stages.hpp"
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

io::RunSchedule make_schedule(const scenario::ScenarioConfig& cfg) {
  io::RunSchedule s;
  s.snapshot_interval = cfg.output.snapshot_interval;
  s.energy_interval = cfg.output.energy_interval;
  s.probe_interval = cfg.output.probe_interval;
  s.progress_interval = cfg.output.progress_interval;
  s.terminal = isatty(STDERR_FILENO) != 0;
  s.stage_count = static_cast<int>(cfg.stages.size());
  for (const StageConfig& st : cfg.stages)  // the last fill stage's box measures the bed
    if (st.kind == StageKind::fill && st.measure_box) s.measure_box = st.measure_box;
  s.stop = [] { return g_stop_signal != 0; };
  return s;
}

std::vector<io::ProbeSpec> probe_specs(const scenario::ScenarioConfig& cfg) {
  std::vector<io::ProbeSpec> out;
  for (const auto& p : cfg.probes) out.push_back({p.name, p.box, p.point, p.box_min, p.box_max});
  return out;
}

/// The log fit of every probe: over the last relax stage that ran (t since it began,
/// default window its last two decades), else over the whole run (t since it began; the
/// scenario's fit_window applies only when the scenario has no relax stage).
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
  if (cfg.output.fit_window && (stage >= 0 || !relax_planned)) window = *cfg.output.fit_window;
  return probes.analyse(stage, window[0], window[1]);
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
  observer.say(fmt::format("  heat generated: friction {:.6g} J, damping {:.6g} J",
                           summary.ledger.friction_heat, summary.ledger.damping_heat));
  observer.say(fmt::format(
      "  particle temperature: peak {:.6g} K at t = {:.6g} s; at the end mean {:.6g} K, "
      "min {:.6g} K, max {:.6g} K",
      summary.temperature.peak, summary.temperature.peak_time, summary.temperature.mean,
      summary.temperature.min, summary.temperature.max));
  for (const auto& w : summary.walls)
    observer.say(fmt::format("  heat taken up by wall \"{}\": {:.6g} J", w.name, w.heat));
  for (const auto& p : summary.probes)
    observer.say(fmt::format(
        "  probe \"{}\" ({} particles): rise {:.4g} K, fit dT = {:.4g} ln t {} {:.4g} K "
        "(R^2 = {:.4f}, {} points, window [{:.4g}, {:.4g}] s{}), t_half = {:.4g} s",
        p.name, p.members, p.final_rise, p.fit.slope, p.fit.intercept < 0.0 ? '-' : '+',
        std::abs(p.fit.intercept), p.fit.r_squared, p.fit.points, p.fit_t0, p.fit_t1,
        p.fit_stage.empty() ? " since the run began" : " of stage " + p.fit_stage, p.t_half));
  observer.say(fmt::format(
      "  outputs: {} snapshots, energy.csv ({} rows), {}summary.json, run.log, "
      "scenario.resolved.toml in {}",
      summary.snapshots.size(), observer.energy().rows(),
      probes.size() > 0 ? fmt::format("probes.csv ({} rows), ", probes.rows()) : "", folder));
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

  const io::RunDirectory dir = io::RunDirectory::create(opt.out, opt.force);
  log.line(fmt::format("  writing to {}", dir.path().string()));
  dir.write_file("scenario.resolved.toml", scenario::resolved_scenario_toml(cfg));

  io::RunSummary summary;
  summary.scenario = label;
  summary.dimension = D;
  summary.particles = static_cast<long>(sim.particles.size());
  summary.duration =
      cfg.stages_given ? std::numeric_limits<double>::quiet_NaN() : cfg.simulation.duration;
  summary.dt = step.dt;
  summary.dt_limited_by = step.limited_by;
  summary.rayleigh_time = step.rayleigh_time;
  summary.hertz_time = step.hertz_time;
  summary.impact_speed = cfg.simulation.impact_speed;
  const double initial_magnitude = io::ledger_magnitude(sim.ledger());

  io::ProbeRecorder probes(probe_specs(cfg), D);
  const io::RunSchedule schedule = make_schedule(cfg);
  io::RunObserver<D> observer(dir, log, summary, probes, schedule);
  int code = kExitOk;
  {
    StopSignalGuard guard;
    try {
      observer.start(sim);
      run_stages(cfg.stages, sim, observer);
      if (g_stop_signal) {
        summary.status = "interrupted";
        summary.message = fmt::format("stopped by signal {} at t = {:.6g} s",
                                      static_cast<int>(g_stop_signal), sim.time());
        code = kExitInterrupted;
      }
    } catch (const NumericalError& e) {
      summary.status = "numerical_error";
      summary.message = e.what();
      code = kExitNumerical;
      observer.abort_stage(sim, "numerical error");
    }
  }
  observer.finish(sim);
  if (code != kExitOk) observer.say("tdem: run stopped: " + summary.message, true);

  summarize_state(sim, observer, schedule, summary);
  summary.energy_scale = std::max(initial_magnitude, io::ledger_magnitude(summary.ledger));
  if (probes.size() > 0) summary.probes = fit_probes(probes, observer, cfg, sim.time());
  report_end(observer, summary, probes, dir.path().string());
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
