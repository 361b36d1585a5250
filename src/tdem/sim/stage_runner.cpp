#include "tdem/sim/stage_runner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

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

/// Coupled stepping until `done` says so, checking every check_interval of simulated time;
/// `each_step` runs after every step, before the observer sees it.
template <int D, class Done, class EachStep>
bool step_until(const StageConfig& stage, Simulation<D>& sim, StageObserver<D>& observer,
                StageResult& result, Done&& done, EachStep&& each_step) {
  const double start = sim.time();
  double next_check = start + stage.check_interval;
  while (true) {
    if (observer.stop_requested()) {
      result.end_reason = "interrupted";
      return false;
    }
    sim.step();
    ++result.steps;
    each_step();
    observer.after_step(stage, sim);
    if (sim.time() >= next_check) {
      next_check += stage.check_interval;
      if (const char* reason = done()) {
        result.end_reason = reason;
        return true;
      }
    }
  }
}

template <int D, class Done>
bool step_until(const StageConfig& stage, Simulation<D>& sim, StageObserver<D>& observer,
                StageResult& result, Done&& done) {
  return step_until(stage, sim, observer, result, std::forward<Done>(done), [] {});
}

template <int D>
bool run_fill(const StageConfig& stage, Simulation<D>& sim, StageObserver<D>& observer,
              StageResult& result) {
  const double start = sim.time();
  const double threshold = quiet_threshold(stage, sim);
  bool grown = stage.fill_mode == FillMode::settle;
  bool was_moving = false;
  // Growth: at each check the radii grow by growth_rate * check_interval, until the target
  // solid fraction; then the packing settles like a plain fill.
  return step_until(stage, sim, observer, result, [&]() -> const char* {
    if (!grown) {
      const double phi = solid_fraction(sim, stage.measure_box);
      if (phi < stage.target_solid_fraction) {
        // the fraction scales with R^D: never overshoot the target
        const double ratio = stage.target_solid_fraction / phi;
        const double limit = D == 3 ? std::cbrt(ratio) : std::sqrt(ratio);
        sim.rescale_radii(std::min(1.0 + stage.growth_rate * stage.check_interval, limit));
      } else {
        grown = true;
      }
    }
    const double ke = kinetic_energy_per_particle(sim);
    was_moving = was_moving || ke > threshold;
    if (stage.duration > 0.0 && sim.time() - start >= stage.duration) return "time cap";
    if (grown && was_moving && ke < threshold) return "quiet";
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
                StageResult& result) {
  Wall<D>& hammer = sim.walls[find_wall(sim, stage.hammer)];
  // Bring the hammer down onto the top of the bed, leaving the requested gap.
  double clearance = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < sim.particles.size(); ++i)
    clearance = std::min(clearance, hammer.clearance(sim.particles.x[i]) - sim.particles.radius[i]);
  if (hammer.kind == WallKind::plane && clearance < std::numeric_limits<double>::max())
    hammer.point += (clearance - stage.hammer_gap) * hammer.normal;
  hammer.mass = stage.hammer_mass;
  hammer.held = false;
  hammer.velocity = stage.hammer_speed * hammer.normal;
  sim.refresh_forces();
  sim.reset_ledger_reference();  // the hammer's kinetic energy enters the account here
  const double start = sim.time();
  const double threshold = quiet_threshold(stage, sim);
  const std::size_t hammer_index = static_cast<std::size_t>(&hammer - sim.walls.data());
  bool turned = false;
  auto each_step = [&] {
    const Wall<D>& w = sim.walls[hammer_index];
    result.hammer_peak_force = std::max(result.hammer_peak_force, std::abs(dot(w.force, w.normal)));
    if (!turned && dot(w.velocity, w.normal) <= 0.0) {
      turned = true;
      if (stage.hold_hammer) sim.hold_wall(hammer_index);
    }
  };
  auto done = [&]() -> const char* {
    if (stage.duration > 0.0 && sim.time() - start >= stage.duration) return "time cap";
    if (turned && kinetic_energy_per_particle(sim) < threshold) return "hammer stopped, bed quiet";
    return nullptr;
  };
  return step_until(stage, sim, observer, result, done, each_step);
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
bool run_relax(const StageConfig& stage, Simulation<D>& sim, StageObserver<D>& observer,
               StageResult& result) {
  auto& p = sim.particles;
  // Deposit heat generated but not yet applied, freeze the network of the current state.
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.fixed_temperature(i)) p.temperature[i] += p.heat_pending[i] / p.heat_capacity[i];
    p.heat_pending[i] = 0.0;
  }
  sim.refresh_forces();
  RelaxationOptions options;
  options.method = stage.solver == RelaxSolver::implicit ? RelaxationMethod::implicit
                                                         : RelaxationMethod::explicit_euler;
  options.implicit_options.first_step = stage.first_step;
  options.implicit_options.growth = stage.step_growth;
  options.implicit_options.max_step = stage.max_step > 0.0 ? stage.max_step : stage.duration / 20.0;
  ConductanceGraph graph = sim.conductance_graph();
  const double limit = graph.explicit_step_limit();
  double first = stage.first_sample;
  if (first <= 0.0) first = std::min(stage.duration, std::max(stage.duration * 1e-6, limit));
  const std::vector<double> times = log_time_grid(first, stage.duration, stage.samples_per_decade);

  auto solver = make_relaxation_solver(graph, options);
  std::vector<double> temperature = p.temperature;
  std::vector<double> radii_at_graph = p.radius;
  double overlap0 = stage.reequilibrate_threshold > 0.0 ? mean_overlap(sim) : 0.0;
  double offset = 0.0;   // stage time at which the current solver started [s]
  double t_prev = 0.0;
  auto book_solver = [&] {
    const HeatFlows& in = solver->stats().heat_in;
    // heat the particles received from walls/sources/thermostats left those accounts
    sim.add_external_heat(-(in.walls + in.sources), -in.thermostats);
    result.steps += solver->stats().steps;
    result.solver_iterations += solver->stats().cg_iterations;
  };
  for (const double t : times) {
    if (observer.stop_requested()) {
      book_solver();
      result.end_reason = "interrupted";
      return false;
    }
    solver->advance_to(temperature, t - offset);
    p.temperature = temperature;
    sim.advance_clock(t - t_prev);
    t_prev = t;
    if (sim.params.thermal_expansion) sim.apply_thermal_expansion();
    observer.relax_sample(stage, sim, t);
    if (stage.reequilibrate_threshold > 0.0 && sim.params.thermal_expansion &&
        overlap_change(sim, radii_at_graph, overlap0) > stage.reequilibrate_threshold) {
      // Re-balance the network mechanically (heat frozen meanwhile), then rebuild the graph.
      book_solver();
      const bool thermal = sim.params.thermal;
      sim.params.thermal = false;
      sim.refresh_forces();
      for (long s = 0; s < stage.reequilibrate_steps; ++s) sim.step();
      sim.params.thermal = thermal;
      ++result.reequilibrations;
      graph = sim.conductance_graph();
      solver = make_relaxation_solver(graph, options);
      offset = t;
      radii_at_graph = p.radius;
      overlap0 = mean_overlap(sim);
    }
  }
  book_solver();
  sim.refresh_forces();
  result.end_reason = "duration";
  return true;
}

}  // namespace

template <int D>
bool run_stage(const StageConfig& stage, Simulation<D>& sim, StageObserver<D>& observer,
               StageResult& result) {
  result = StageResult{};
  result.name = stage.name;
  result.kind = stage.kind;
  result.start_time = sim.time();
  const EnergyLedger before = sim.ledger();
  observer.stage_begin(stage, sim);
  bool ok = true;
  switch (stage.kind) {
    case StageKind::fill:
      ok = run_fill(stage, sim, observer, result);
      break;
    case StageKind::impact:
      ok = run_impact(stage, sim, observer, result);
      break;
    case StageKind::relax:
      ok = run_relax(stage, sim, observer, result);
      break;
    case StageKind::run: {
      const double end = sim.time() + stage.duration;
      StageConfig timed = stage;
      timed.check_interval = std::min(stage.check_interval, std::max(stage.duration, 1e-300));
      ok = step_until(timed, sim, observer, result,
                      [&]() -> const char* { return sim.time() >= end * (1 - 1e-12) ? "duration" : nullptr; });
      break;
    }
  }
  const EnergyLedger after = sim.ledger();
  result.end_time = sim.time();
  result.friction_heat = after.friction_heat - before.friction_heat;
  result.damping_heat = after.damping_heat - before.damping_heat;
  result.closure_error = sim.closure_error();
  observer.stage_end(stage, sim, result);
  return ok;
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

#define TDEM_INSTANTIATE_STAGES(D)                                                          \
  template double kinetic_energy_per_particle<D>(const Simulation<D>&);                     \
  template double quiet_threshold<D>(const StageConfig&, const Simulation<D>&);             \
  template MeasureBox<D> measure_box<D>(const Simulation<D>&,                               \
                                        const std::optional<std::array<double, 6>>&);       \
  template double solid_fraction<D>(const Simulation<D>&,                                   \
                                    const std::optional<std::array<double, 6>>&);           \
  template bool run_stage<D>(const StageConfig&, Simulation<D>&, StageObserver<D>&,         \
                             StageResult&);                                                 \
  template std::vector<StageResult> run_stages<D>(const std::vector<StageConfig>&,          \
                                                  Simulation<D>&, StageObserver<D>&);
TDEM_INSTANTIATE_STAGES(2)
TDEM_INSTANTIATE_STAGES(3)

}  // namespace tdem
