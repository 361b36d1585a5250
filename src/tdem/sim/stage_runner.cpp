#include "tdem/sim/stage_runner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "tdem/core/archive.hpp"
#include "tdem/core/error.hpp"
#include "tdem/sim/probe.hpp"
#include "tdem/thermal/relaxation_solver.hpp"

namespace tdem {

template <int D>
double kinetic_energy_per_particle(const Simulation<D>& sim) {
  const auto& p = sim.particles;
  double e = 0.0;
  long free = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fixed_motion(i)) continue;
    e += 0.5 * p.mass[i] * norm2(p.v[i]) + 0.5 * p.inertia[i] * spin_dot(p.w[i], p.w[i]);
    ++free;
  }
  return free > 0 ? e / static_cast<double>(free) : 0.0;
}

template <int D>
double quiet_threshold(const StageConfig& stage, const Simulation<D>& sim) {
  if (stage.kinetic_energy_per_particle) return *stage.kinetic_energy_per_particle;
  const auto& p = sim.particles;
  double m = 0.0;
  for (double mi : p.mass) m += mi;
  m = p.size() > 0 ? m / static_cast<double>(p.size()) : 0.0;
  return 0.5 * m * stage.quiet_speed * stage.quiet_speed;
}

template <int D>
MeasureBox<D> measure_box(const Simulation<D>& sim,
                          const std::optional<std::array<double, 6>>& box) {
  const auto& p = sim.particles;
  MeasureBox<D> b;
  if (box) {
    for (int d = 0; d < D; ++d) {
      b.lo[d] = (*box)[d];
      b.hi[d] = (*box)[3 + d];
    }
    return b;
  }
  if (p.size() == 0) return b;
  for (int d = 0; d < D; ++d) {
    b.lo[d] = std::numeric_limits<double>::max();
    b.hi[d] = std::numeric_limits<double>::lowest();
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < D; ++d) {
      b.lo[d] = std::min(b.lo[d], p.x[i][d] - p.radius[i]);
      b.hi[d] = std::max(b.hi[d], p.x[i][d] + p.radius[i]);
    }
  return b;
}

template <int D>
double solid_fraction(const Simulation<D>& sim, const std::optional<std::array<double, 6>>& box) {
  const auto& p = sim.particles;
  if (p.size() == 0) return 0.0;
  const MeasureBox<D> b = measure_box(sim, box);
  double solid = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!b.contains(p.x[i])) continue;
    const double r = p.radius[i];
    solid += D == 3 ? 4.0 / 3.0 * std::numbers::pi * r * r * r : std::numbers::pi * r * r;
  }
  const double volume = b.volume();
  return volume > 0.0 ? solid / volume : 0.0;
}

namespace {

/// The health monitor of a stage (when the observer gives limits): made at the stage's
/// first step, restored from the progress of a resumed stage; trouble goes to the observer
/// and stops the run with NumericalError (exit 3).
template <int D>
class StageHealth {
 public:
  StageHealth(const StageConfig& stage, const Simulation<D>& sim, StageObserver<D>& observer,
              StageProgress& pr, bool relax)
      : m_stage(stage), m_sim(sim), m_observer(observer), m_pr(pr) {
    const HealthLimits* limits = observer.health_limits();
    if (!limits) return;
    HealthLimits own = *limits;
    if (relax) {  // frozen positions: non-finite values (temperatures) are what can go wrong
      own.max_overlap_ratio = 0.0;
      own.energy_growth = 0.0;
    }
    m_monitor.emplace(sim, own);
    if (!pr.health_state.empty()) {
      ArchiveReader in(pr.health_state.data(), pr.health_state.size());
      m_monitor->persist(in);
    }
  }
  void after_step() {
    if (m_monitor) report(m_monitor->after_step(m_sim));
  }
  void check() {
    if (m_monitor) report(m_monitor->check(m_sim));
  }
  /// Into the progress, before a checkpoint.
  void save() {
    if (!m_monitor) return;
    ArchiveWriter out;
    m_monitor->persist(out);
    m_pr.health_state = out.bytes();
  }

 private:
  void report(const std::optional<HealthDiagnosis>& d) {
    if (!d) return;
    save();
    m_observer.trouble(m_stage, m_sim, m_pr, *d);
    throw NumericalError(d->message());
  }
  const StageConfig& m_stage;
  const Simulation<D>& m_sim;
  StageObserver<D>& m_observer;
  StageProgress& m_pr;
  std::optional<HealthMonitor<D>> m_monitor;
};

/// Coupled stepping until `done` says so, checking every check_interval of simulated time;
/// `each_step` runs after every step, before the observer sees it. Between two steps the
/// stage's state is all in `pr` and the simulation: there it may be checkpointed.
template <int D, class Done, class EachStep>
bool step_until(const StageConfig& stage, Simulation<D>& sim, StageObserver<D>& observer,
                StageProgress& pr, Done&& done, EachStep&& each_step) {
  StageHealth<D> health(stage, sim, observer, pr, false);
  auto checkpoint = [&] {
    health.save();
    observer.checkpoint(stage, sim, pr);
  };
  while (true) {
    if (observer.stop_requested()) {
      pr.result.end_reason = "interrupted";
      checkpoint();
      return false;
    }
    sim.step();
    ++pr.result.steps;
    each_step();
    observer.after_step(stage, sim);
    health.after_step();
    if (sim.time() >= pr.next_check) {
      pr.next_check += stage.check_interval;
      if (const char* reason = done()) {
        pr.result.end_reason = reason;
        health.check();
        return true;
      }
    }
    if (observer.checkpoint_due(sim)) checkpoint();
  }
}

template <int D, class Done>
bool step_until(const StageConfig& stage, Simulation<D>& sim, StageObserver<D>& observer,
                StageProgress& pr, Done&& done) {
  return step_until(stage, sim, observer, pr, std::forward<Done>(done), [] {});
}

template <int D>
bool run_fill(const StageConfig& stage, Simulation<D>& sim, StageObserver<D>& observer,
              StageProgress& pr) {
  if (!pr.begun) {
    pr.threshold = quiet_threshold(stage, sim);
    pr.grown = stage.fill_mode == FillMode::settle;
    pr.was_moving = false;
    pr.begun = true;
  }
  // Growth: at each check the radii grow by growth_rate * check_interval, until the target
  // solid fraction; then the packing settles like a plain fill.
  return step_until(stage, sim, observer, pr, [&]() -> const char* {
    if (!pr.grown) {
      const double phi = solid_fraction(sim, stage.measure_box);
      if (phi < stage.target_solid_fraction) {
        // the fraction scales with R^D: never overshoot the target
        const double ratio = stage.target_solid_fraction / phi;
        const double limit = D == 3 ? std::cbrt(ratio) : std::sqrt(ratio);
        sim.rescale_radii(std::min(1.0 + stage.growth_rate * stage.check_interval, limit));
      } else {
        pr.grown = true;
      }
    }
    const double ke = kinetic_energy_per_particle(sim);
    pr.was_moving = pr.was_moving || ke > pr.threshold;
    if (stage.duration > 0.0 && sim.time() - pr.start >= stage.duration) return "time cap";
    if (pr.grown && pr.was_moving && ke < pr.threshold) return "quiet";
    return nullptr;
  });
}

template <int D>
int find_wall(const Simulation<D>& sim, const std::string& name) {
  for (std::size_t k = 0; k < sim.walls.size(); ++k)
    if (sim.walls[k].name == name) return static_cast<int>(k);
  throw std::invalid_argument("impact stage: no wall named '" + name + "'");
}

template <int D>
bool run_impact(const StageConfig& stage, Simulation<D>& sim, StageObserver<D>& observer,
                StageProgress& pr) {
  if (!pr.begun) {
    Wall<D>& hammer = sim.walls[find_wall(sim, stage.hammer)];
    // Bring the hammer down onto the top of the bed, leaving the requested gap.
    double clearance = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < sim.particles.size(); ++i)
      clearance =
          std::min(clearance, hammer.clearance(sim.particles.x[i]) - sim.particles.radius[i]);
    if (hammer.kind == WallKind::plane && clearance < std::numeric_limits<double>::max())
      hammer.point += (clearance - stage.hammer_gap) * hammer.normal;
    hammer.mass = stage.hammer_mass;
    hammer.held = false;
    hammer.velocity = stage.hammer_speed * hammer.normal;
    sim.refresh_forces();
    sim.reset_ledger_reference();  // the hammer's kinetic energy enters the account here
    pr.threshold = quiet_threshold(stage, sim);
    pr.hammer = static_cast<std::uint64_t>(&hammer - sim.walls.data());
    pr.turned = false;
    pr.begun = true;
  }
  auto each_step = [&] {
    const Wall<D>& w = sim.walls[pr.hammer];
    pr.result.hammer_peak_force =
        std::max(pr.result.hammer_peak_force, std::abs(dot(w.force, w.normal)));
    if (!pr.turned && dot(w.velocity, w.normal) <= 0.0) {
      pr.turned = true;
      if (stage.hold_hammer) sim.hold_wall(pr.hammer);
    }
  };
  auto done = [&]() -> const char* {
    if (stage.duration > 0.0 && sim.time() - pr.start >= stage.duration) return "time cap";
    if (pr.turned && kinetic_energy_per_particle(sim) < pr.threshold)
      return "hammer stopped, bed quiet";
    return nullptr;
  };
  return step_until(stage, sim, observer, pr, done, each_step);
}

/// Largest change of a radius since the graph was built, over the mean overlap [-].
template <int D>
double overlap_change(const Simulation<D>& sim, const std::vector<double>& radii_at_graph,
                      double mean_overlap) {
  double worst = 0.0;
  for (std::size_t i = 0; i < sim.particles.size(); ++i)
    worst = std::max(worst, std::abs(sim.particles.radius[i] - radii_at_graph[i]));
  return mean_overlap > 0.0 ? 2.0 * worst / mean_overlap : 0.0;
}

template <int D>
double mean_overlap(const Simulation<D>& sim) {
  const auto& list = sim.neighbor_list();
  const auto& p = sim.particles;
  double sum = 0.0;
  long n = 0;
  for (std::size_t i = 0; i + 1 < list.offsets().size(); ++i)
    for (std::uint32_t k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
      const std::uint32_t j = list.partners()[k];
      const double delta = p.radius[i] + p.radius[j] - norm(p.x[j] - p.x[i]);
      if (delta > 0.0) {
        sum += delta;
        ++n;
      }
    }
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

template <int D>
RelaxationOptions relaxation_options(const StageConfig& stage) {
  RelaxationOptions options;
  options.method = stage.solver == RelaxSolver::implicit ? RelaxationMethod::implicit
                                                         : RelaxationMethod::explicit_euler;
  options.implicit_options.first_step = stage.first_step;
  options.implicit_options.growth = stage.step_growth;
  options.implicit_options.max_step = stage.max_step > 0.0 ? stage.max_step : stage.duration / 20.0;
  return options;
}

template <int D>
bool run_relax(const StageConfig& stage, Simulation<D>& sim, StageObserver<D>& observer,
               StageProgress& pr) {
  auto& p = sim.particles;
  const RelaxationOptions options = relaxation_options<D>(stage);
  std::unique_ptr<RelaxationSolver> solver;
  if (!pr.begun) {
    // Deposit heat generated but not yet applied, freeze the network of the current state.
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!p.fixed_temperature(i)) p.temperature[i] += p.heat_pending[i] / p.heat_capacity[i];
      p.heat_pending[i] = 0.0;
    }
    sim.refresh_forces();
    ConductanceGraph graph = sim.conductance_graph();
    const double limit = graph.explicit_step_limit();
    double first = stage.first_sample;
    if (first <= 0.0) first = std::min(stage.duration, std::max(stage.duration * 1e-6, limit));
    pr.times = log_time_grid(first, stage.duration, stage.samples_per_decade);
    solver = make_relaxation_solver(std::move(graph), options);
    pr.temperature = p.temperature;
    pr.radii_at_graph = p.radius;
    pr.overlap0 = stage.reequilibrate_threshold > 0.0 ? mean_overlap(sim) : 0.0;
    pr.offset = 0.0;  // stage time at which the current solver started [s]
    pr.t_prev = 0.0;
    pr.sample = 0;
    pr.begun = true;
  } else {
    // resumed: the network of the restored state is the one the solver was built on
    solver = make_relaxation_solver(sim.conductance_graph(), options);
    ArchiveReader in(pr.solver_state.data(), pr.solver_state.size());
    solver->load(in);
  }
  auto book_solver = [&] {
    const HeatFlows& heat = solver->stats().heat_in;
    // heat the particles received from walls/sources/thermostats left those accounts
    sim.add_external_heat(-(heat.walls + heat.sources), -heat.thermostats);
    pr.result.steps += solver->stats().steps;
    pr.result.solver_iterations += solver->stats().cg_iterations;
  };
  auto take_checkpoint = [&] {
    ArchiveWriter out;
    solver->save(out);
    pr.solver_state = out.bytes();
    observer.checkpoint(stage, sim, pr);
    pr.solver_state.clear();
  };
  for (; pr.sample < pr.times.size(); ++pr.sample) {
    const double t = pr.times[pr.sample];
    if (observer.stop_requested()) {
      pr.result.end_reason = "interrupted";
      take_checkpoint();
      book_solver();
      return false;
    }
    if (pr.sample > 0 && observer.checkpoint_due(sim)) take_checkpoint();
    solver->advance_to(pr.temperature, t - pr.offset);
    p.temperature = pr.temperature;
    sim.advance_clock(t - pr.t_prev);
    pr.t_prev = t;
    if (sim.params.thermal_expansion) sim.apply_thermal_expansion();
    observer.relax_sample(stage, sim, t);
    if (stage.reequilibrate_threshold > 0.0 && sim.params.thermal_expansion &&
        overlap_change(sim, pr.radii_at_graph, pr.overlap0) > stage.reequilibrate_threshold) {
      // Re-balance the network mechanically (heat frozen meanwhile), then rebuild the graph.
      book_solver();
      const bool thermal = sim.params.thermal;
      sim.params.thermal = false;
      sim.refresh_forces();
      for (long s = 0; s < stage.reequilibrate_steps; ++s) sim.step();
      sim.params.thermal = thermal;
      ++pr.result.reequilibrations;
      solver = make_relaxation_solver(sim.conductance_graph(), options);
      pr.offset = t;
      pr.radii_at_graph = p.radius;
      pr.overlap0 = mean_overlap(sim);
    }
  }
  book_solver();
  sim.refresh_forces();
  StageHealth<D>(stage, sim, observer, pr, true).check();
  pr.result.end_reason = "duration";
  return true;
}

}  // namespace

template <int D>
bool run_stage(const StageConfig& stage, Simulation<D>& sim, StageObserver<D>& observer,
               StageResult& result, StageProgress& pr) {
  if (!pr.begun) {
    pr.result = StageResult{};
    pr.result.name = stage.name;
    pr.result.kind = stage.kind;
    pr.result.start_time = sim.time();
    pr.before = sim.ledger();
    pr.start = sim.time();
    pr.next_check = pr.start + stage.check_interval;
    observer.stage_begin(stage, sim);
  } else {
    observer.stage_resume(stage, sim);
  }
  bool ok = true;
  switch (stage.kind) {
    case StageKind::fill:
      ok = run_fill(stage, sim, observer, pr);
      break;
    case StageKind::impact:
      ok = run_impact(stage, sim, observer, pr);
      break;
    case StageKind::relax:
      ok = run_relax(stage, sim, observer, pr);
      break;
    case StageKind::run: {
      const double end = pr.start + stage.duration;
      StageConfig timed = stage;
      timed.check_interval = std::min(stage.check_interval, std::max(stage.duration, 1e-300));
      if (!pr.begun) pr.next_check = pr.start + timed.check_interval;
      pr.begun = true;
      ok = step_until(timed, sim, observer, pr, [&]() -> const char* {
        return sim.time() >= end * (1 - 1e-12) ? "duration" : nullptr;
      });
      break;
    }
  }
  const EnergyLedger after = sim.ledger();
  pr.result.end_time = sim.time();
  pr.result.friction_heat = after.friction_heat - pr.before.friction_heat;
  pr.result.damping_heat = after.damping_heat - pr.before.damping_heat;
  pr.result.plastic_heat = after.plastic_heat - pr.before.plastic_heat;
  pr.result.closure_error = sim.closure_error();
  result = pr.result;
  observer.stage_end(stage, sim, result);
  return ok;
}

template <int D>
bool run_stage(const StageConfig& stage, Simulation<D>& sim, StageObserver<D>& observer,
               StageResult& result) {
  StageProgress fresh;
  return run_stage(stage, sim, observer, result, fresh);
}

template <int D>
std::vector<StageResult> run_stages(const std::vector<StageConfig>& stages, Simulation<D>& sim,
                                    StageObserver<D>& observer) {
  std::vector<StageResult> results;
  for (const auto& stage : stages) {
    StageResult r;
    const bool ok = run_stage(stage, sim, observer, r);
    results.push_back(r);
    if (!ok) break;
  }
  return results;
}

#define TDEM_INSTANTIATE_STAGES(D)                                                                 \
  template double kinetic_energy_per_particle<D>(const Simulation<D>&);                            \
  template double quiet_threshold<D>(const StageConfig&, const Simulation<D>&);                    \
  template MeasureBox<D> measure_box<D>(const Simulation<D>&,                                      \
                                        const std::optional<std::array<double, 6>>&);              \
  template double solid_fraction<D>(const Simulation<D>&,                                          \
                                    const std::optional<std::array<double, 6>>&);                  \
  template bool run_stage<D>(const StageConfig&, Simulation<D>&, StageObserver<D>&, StageResult&); \
  template bool run_stage<D>(const StageConfig&, Simulation<D>&, StageObserver<D>&, StageResult&,  \
                             StageProgress&);                                                      \
  template std::vector<StageResult> run_stages<D>(const std::vector<StageConfig>&, Simulation<D>&, \
                                                  StageObserver<D>&);
TDEM_INSTANTIATE_STAGES(2)
TDEM_INSTANTIATE_STAGES(3)

}  // namespace tdem
