#include "tdem/sim/health_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "tdem/sim/time_step.hpp"

namespace tdem {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

template <int D>
std::array<double, 3> to3(const Vec<D>& v) {
  std::array<double, 3> a{};
  for (int d = 0; d < D; ++d) a[d] = v[d];
  return a;
}

template <int D>
bool finite(const Vec<D>& v) {
  for (int d = 0; d < D; ++d)
    if (!std::isfinite(v[d])) return false;
  return true;
}
inline bool finite_spin(double w) {
  return std::isfinite(w);
}
inline bool finite_spin(const Vec3& w) {
  return finite(w);
}
inline double zero_times(double w) {
  return 0.0 * w;
}
inline double zero_times(const Vec3& w) {
  return 0.0 * w[0] + 0.0 * w[1] + 0.0 * w[2];
}

std::string vec_text(const std::array<double, 3>& a, int dim) {
  return dim == 2 ? fmt::format("({:.6g}, {:.6g})", a[0], a[1])
                  : fmt::format("({:.6g}, {:.6g}, {:.6g})", a[0], a[1], a[2]);
}

double speed_of(const std::array<double, 3>& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

template <int D>
HealthDiagnosis make_diagnosis(const Simulation<D>& sim, HealthProblem kind, long i) {
  HealthDiagnosis g;
  g.kind = kind;
  g.dimension = D;
  g.step = sim.step_count();
  g.time = sim.time();
  g.index = i;
  if (i >= 0) {
    const auto& p = sim.particles;
    g.id = p.id[i];
    g.position = to3(p.x[i]);
    g.velocity = to3(p.v[i]);
    g.radius = p.radius[i];
  }
  return g;
}

/// Non-finite fields of particle i, in causal order (force first); "" when all are finite.
template <int D>
std::string nonfinite_fields(const ParticleStore<D>& p, std::size_t i, bool& state) {
  std::string out;
  auto add = [&](bool ok, const char* name, bool is_state) {
    if (ok) return;
    if (!out.empty()) out += ", ";
    out += name;
    state = state || is_state;
  };
  state = false;
  add(finite(p.f[i]), "force", false);
  add(finite_spin(p.torque[i]), "torque", false);
  add(finite(p.v[i]), "velocity", true);
  add(finite_spin(p.w[i]), "spin", true);
  add(finite(p.x[i]), "position", true);
  add(std::isfinite(p.radius[i]), "radius", true);
  add(std::isfinite(p.temperature[i]), "temperature", true);
  add(std::isfinite(p.heat_rate[i]), "heat rate", false);
  return out;
}

template <int D>
std::optional<HealthDiagnosis> check_nan(const Simulation<D>& sim, const HealthLimits& limits) {
  const auto& p = sim.particles;
  const std::size_t n = p.size();
  // fast pass: 0 * x is 0 for finite x and NaN for NaN and +-Inf
  double acc = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) acc += 0.0 * p.x[i][d] + 0.0 * p.v[i][d] + 0.0 * p.f[i][d];
    acc += zero_times(p.w[i]) + zero_times(p.torque[i]) + 0.0 * p.radius[i] +
           0.0 * p.temperature[i] + 0.0 * p.heat_rate[i];
  }
  if (!std::isfinite(acc)) {
    // the lowest index whose state is non-finite, else the lowest with a non-finite force
    long first_state = -1, first_any = -1;
    std::string fields_state, fields_any;
    for (std::size_t i = 0; i < n && first_state < 0; ++i) {
      bool state = false;
      std::string f = nonfinite_fields(p, i, state);
      if (f.empty()) continue;
      if (state) {
        first_state = static_cast<long>(i);
        fields_state = f;
      } else if (first_any < 0) {
        first_any = static_cast<long>(i);
        fields_any = f;
      }
    }
    const long i = first_state >= 0 ? first_state : first_any;
    HealthDiagnosis g = make_diagnosis(sim, HealthProblem::nan, i);
    g.field = first_state >= 0 ? fields_state : fields_any;
    // the fastest finite particle sets the speed the step must resolve
    double v_max = 0.0;
    for (std::size_t k = 0; k < n; ++k)
      if (finite(p.v[k])) v_max = std::max(v_max, norm(p.v[k]));
    g.value = std::numeric_limits<double>::quiet_NaN();
    g.likely_cause = health_likely_cause(sim, HealthProblem::nan, i, -1, -1, v_max, limits);
    g.likely_cause = "non-finite " + g.field + "; " + g.likely_cause;
    return g;
  }
  for (std::size_t k = 0; k < sim.walls.size(); ++k) {
    const Wall<D>& w = sim.walls[k];
    std::string f;
    if (!finite(w.point)) f += "point";
    if (!finite(w.velocity)) f += f.empty() ? "velocity" : ", velocity";
    if (!finite(w.force)) f += f.empty() ? "force" : ", force";
    if (f.empty()) continue;
    HealthDiagnosis g = make_diagnosis(sim, HealthProblem::nan, -1);
    g.wall = static_cast<int>(k);
    g.wall_name = w.name;
    g.field = f;
    g.position = to3(w.point);
    g.velocity = to3(w.velocity);
    g.likely_cause = fmt::format(
        "non-finite wall {}; time step dt = {:.3g} s (a free wall moves by the force of "
        "its contacts: check its mass M = {:.3g} kg and the contacts' stiffness)",
        f, sim.params.dt, w.mass);
    return g;
  }
  return std::nullopt;
}

template <int D>
void include_wall(const Wall<D>& w, Vec<D>& lo, Vec<D>& hi) {
  with_geometry(w.kind, [&]<class G>() { G::bounds(w, lo, hi); });
}

template <int D>
std::optional<HealthDiagnosis> check_domain(const Simulation<D>& sim, const HealthLimits& limits,
                                            const HealthReference<D>& ref) {
  Vec<D> lo = ref.lo, hi = ref.hi;
  if (!limits.domain_box)  // the default box follows the walls (a hammer, a moving punch)
    for (const Wall<D>& w : sim.walls) include_wall(w, lo, hi);
  const auto& p = sim.particles;
  long worst = -1;
  double worst_excess = 0.0;  // [m]
  for (std::size_t i = 0; i < p.size(); ++i) {
    double excess = 0.0;
    for (int d = 0; d < D; ++d) excess = std::max({excess, lo[d] - p.x[i][d], p.x[i][d] - hi[d]});
    if (excess > worst_excess) {
      worst_excess = excess;
      worst = static_cast<long>(i);
    }
  }
  if (worst < 0) return std::nullopt;
  HealthDiagnosis g = make_diagnosis(sim, HealthProblem::left_domain, worst);
  g.value = worst_excess;
  g.limit = 0.0;
  g.box_lo = to3(lo);
  g.box_hi = to3(hi);
  g.likely_cause = health_likely_cause(sim, HealthProblem::left_domain, worst, -1, -1,
                                       speed_of(g.velocity), limits);
  return g;
}

template <int D>
std::optional<HealthDiagnosis> check_overlap(const Simulation<D>& sim, const HealthLimits& limits) {
  const double lim = limits.max_overlap_ratio;
  const auto& p = sim.particles;
  const auto& list = sim.neighbor_list();
  long wi = -1, wj = -1;
  int ww = -1;
  double worst = lim;  // overlap / smaller radius [-]
  if (list.rows() == p.size()) {
    const auto& off = list.offsets();
    const auto& partners = list.partners();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double ri = p.radius[i];
      for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
        const std::uint32_t j = partners[k];
        const double r_min = std::min(ri, p.radius[j]);
        const double reach = ri + p.radius[j] - worst * r_min;  // d below this: too deep [m]
        if (reach <= 0.0 || norm2(p.x[j] - p.x[i]) >= reach * reach) continue;
        worst = (ri + p.radius[j] - norm(p.x[j] - p.x[i])) / r_min;
        wi = static_cast<long>(i);
        wj = static_cast<long>(j);
      }
    }
  }
  for (std::size_t k = 0; k < sim.walls.size(); ++k)
    for (std::size_t i = 0; i < p.size(); ++i) {
      double delta = 0.0;
      Vec<D> n;
      if (!sim.walls[k].touch(p.x[i], p.radius[i], delta, n) || delta <= worst * p.radius[i])
        continue;
      worst = delta / p.radius[i];
      wi = static_cast<long>(i);
      wj = -1;
      ww = static_cast<int>(k);
    }
  if (wi < 0) return std::nullopt;
  HealthDiagnosis g = make_diagnosis(sim, HealthProblem::overlap, wi);
  g.value = worst;
  g.limit = lim;
  Vec<D> v_rel = p.v[wi];
  if (wj >= 0) {
    g.other_index = wj;
    g.other_id = p.id[wj];
    v_rel -= p.v[wj];
  } else {
    g.wall = ww;
    g.wall_name = sim.walls[ww].name;
    v_rel -= sim.walls[ww].velocity;
  }
  g.likely_cause =
      health_likely_cause(sim, HealthProblem::overlap, wi, wj, ww, norm(v_rel), limits);
  return g;
}

double largest_account(const EnergyLedger& e) {
  return std::max({std::abs(e.kinetic), std::abs(e.rotational), std::abs(e.elastic),
                   std::abs(e.gravitational), std::abs(e.hammer_kinetic), std::abs(e.wall_work),
                   std::abs(e.heat_particles), std::abs(e.heat_walls), std::abs(e.heat_thermostats),
                   std::abs(e.dissipated)});
}

template <int D>
std::optional<HealthDiagnosis> check_energy(const Simulation<D>& sim, const HealthLimits& limits,
                                            HealthReference<D>& ref) {
  const EnergyLedger e = sim.ledger();
  const double e0 = sim.initial_energy();
  if (e0 != ref.initial_energy) {  // the ledger reference was reset: measure from there
    ref.initial_energy = e0;
    ref.closure = 0.0;
  }
  ref.energy_scale = std::max({ref.energy_scale, std::abs(e0), largest_account(e)});
  const double growth = e.total() - e0 - ref.closure;  // [J]
  const bool bad = !std::isfinite(growth);
  if (!bad && (limits.energy_growth <= 0.0 || growth <= limits.energy_growth * ref.energy_scale))
    return std::nullopt;
  // the fastest particle is the likely seat of the instability
  const auto& p = sim.particles;
  long fastest = -1;
  double v_max = -1.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (const double v = norm(p.v[i]); v > v_max) {
      v_max = v;
      fastest = static_cast<long>(i);
    }
  HealthDiagnosis g =
      make_diagnosis(sim, bad ? HealthProblem::nan : HealthProblem::energy_growth, fastest);
  g.energy_growth = growth;
  g.energy_scale = ref.energy_scale;
  g.value = ref.energy_scale > 0.0 ? growth / ref.energy_scale : kInf;
  g.limit = limits.energy_growth;
  if (bad) g.field = "energy ledger";
  g.likely_cause =
      fastest < 0 ? std::string("no particles: a wall's energy")
                  : health_likely_cause(sim, g.kind, fastest, -1, -1, std::max(v_max, 0.0), limits);
  if (bad) g.likely_cause = "non-finite energy ledger; " + g.likely_cause;
  return g;
}

}  // namespace

const char* health_problem_name(HealthProblem kind) {
  switch (kind) {
    case HealthProblem::nan:
      return "nan";
    case HealthProblem::overlap:
      return "overlap";
    case HealthProblem::energy_growth:
      return "energy_growth";
    case HealthProblem::left_domain:
      return "left_domain";
  }
  return "nan";
}

std::string HealthDiagnosis::message() const {
  const std::string at = vec_text(position, dimension);
  std::string what;
  switch (kind) {
    case HealthProblem::nan:
      what = index >= 0  ? fmt::format("particle id {} at {} m has a non-finite {}", id, at, field)
             : wall >= 0 ? fmt::format("wall '{}' (index {}) at {} m has a non-finite {}",
                                       wall_name, wall, at, field)
                         : fmt::format("a non-finite {}", field);
      break;
    case HealthProblem::overlap:
      what = other_index >= 0
                 ? fmt::format(
                       "particle id {} at {} m overlaps particle id {} by {:.3g} of the "
                       "smaller radius (limit {:.3g})",
                       id, at, other_id, value, limit)
                 : fmt::format(
                       "particle id {} at {} m overlaps wall '{}' by {:.3g} of its "
                       "radius (limit {:.3g})",
                       id, at, wall_name, value, limit);
      break;
    case HealthProblem::energy_growth:
      what = fmt::format(
          "the energy ledger gained {:.3g} J that no account explains, {:.3g} of the ledger "
          "scale {:.3g} J (limit {:.3g}); the fastest particle is id {} at {} m",
          energy_growth, value, energy_scale, limit, id, at);
      break;
    case HealthProblem::left_domain:
      what = fmt::format("particle id {} at {} m left the domain box {} .. {} m by {:.3g} m", id,
                         at, vec_text(box_lo, dimension), vec_text(box_hi, dimension), value);
      break;
  }
  std::string s = fmt::format("numerical trouble at step {} (t = {:.6g} s): {}.", step, time, what);
  s += fmt::format("\n  check '{}'", health_problem_name(kind));
  if (index >= 0)
    s += fmt::format("; particle index {}: velocity {} m/s (|v| = {:.4g} m/s), radius {:.4g} m",
                     index, vec_text(velocity, dimension), speed_of(velocity), radius);
  s += fmt::format(".\n  likely cause: {}.", likely_cause);
  return s;
}

template <int D>
HealthReference<D> make_health_reference(const Simulation<D>& sim, const HealthLimits& limits) {
  HealthReference<D> ref;
  ref.initial_energy = sim.initial_energy();
  const EnergyLedger e = sim.ledger();
  ref.closure = e.total() - ref.initial_energy;
  ref.energy_scale = std::max(std::abs(ref.initial_energy), largest_account(e));
  if (limits.domain_box) {
    for (int d = 0; d < D; ++d) {
      ref.lo[d] = (*limits.domain_box)[d];
      ref.hi[d] = (*limits.domain_box)[3 + d];
    }
  } else if (!limits.check_domain) {
    for (int d = 0; d < D; ++d) {
      ref.lo[d] = -kInf;
      ref.hi[d] = kInf;
    }
  } else {
    const auto& p = sim.particles;
    for (int d = 0; d < D; ++d) {
      ref.lo[d] = kInf;
      ref.hi[d] = -kInf;
    }
    double r_max = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      r_max = std::max(r_max, p.radius[i]);
      for (int d = 0; d < D; ++d) {
        ref.lo[d] = std::min(ref.lo[d], p.x[i][d] - p.radius[i]);
        ref.hi[d] = std::max(ref.hi[d], p.x[i][d] + p.radius[i]);
      }
    }
    for (const Wall<D>& w : sim.walls) include_wall(w, ref.lo, ref.hi);
    if (!(ref.lo[0] <= ref.hi[0])) return ref;  // nothing to bound
    double extent = 0.0;
    for (int d = 0; d < D; ++d) extent = std::max(extent, ref.hi[d] - ref.lo[d]);
    const double margin = std::max(limits.domain_margin * extent, 10.0 * r_max);
    for (int d = 0; d < D; ++d) {
      ref.lo[d] -= margin;
      ref.hi[d] += margin;
    }
  }
  return ref;
}

template <int D>
std::optional<HealthDiagnosis> check_health(const Simulation<D>& sim, const HealthLimits& limits,
                                            HealthReference<D>& ref) {
  if (auto g = check_nan(sim, limits)) return g;
  if (limits.check_domain)
    if (auto g = check_domain(sim, limits, ref)) return g;
  if (limits.max_overlap_ratio > 0.0)
    if (auto g = check_overlap(sim, limits)) return g;
  return check_energy(sim, limits, ref);
}

template <int D>
std::string health_likely_cause(const Simulation<D>& sim, HealthProblem kind, long i, long j, int w,
                                double v, const HealthLimits& limits) {
  const double dt = sim.params.dt;
  if (i < 0) return fmt::format("time step dt = {:.3g} s", dt);
  const auto& p = sim.particles;
  const Material& mi = sim.materials[p.material[i]];
  double r_min = p.radius[i], t_r = rayleigh_time(mi, p.radius[i]);
  double m_eff = 0.5 * p.mass[i], r_eff = 0.5 * p.radius[i];  // like a collision with a twin
  double e_star = sim.materials.pair(p.material[i], p.material[i]).e_star;
  if (j >= 0) {
    r_min = std::min(r_min, p.radius[j]);
    t_r = std::min(t_r, rayleigh_time(sim.materials[p.material[j]], p.radius[j]));
    m_eff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
    r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
    e_star = sim.materials.pair(p.material[i], p.material[j]).e_star;
  } else if (w >= 0) {
    m_eff = p.mass[i];
    r_eff = p.radius[i];
    e_star = sim.materials.pair(p.material[i], sim.walls[w].material).e_star;
  }
  if (kind == HealthProblem::overlap && m_eff > 0.0) {
    // the approach speed of a Hertz collision now at overlap delta and relative speed v:
    // 1/2 m* v0^2 = 1/2 m* v^2 + 8/15 E* sqrt(R*) delta^(5/2)
    double delta = 0.0;
    Vec<D> n;
    if (j >= 0)
      delta = p.radius[i] + p.radius[j] - norm(p.x[j] - p.x[i]);
    else if (w >= 0)
      sim.walls[w].touch(p.x[i], p.radius[i], delta, n);
    if (delta > 0.0)
      v = std::sqrt(v * v + 16.0 / 15.0 * e_star * std::sqrt(r_eff) * std::pow(delta, 2.5) / m_eff);
  }
  const double dt_rayleigh = kHealthRayleighSafety * t_r;  // [s]
  const bool has_speed = v > 0.0 && std::isfinite(v) && m_eff > 0.0 && e_star > 0.0;
  const double t_c = has_speed ? hertz_collision_time(m_eff, r_eff, e_star, v) : kInf;  // [s]
  const double dt_hertz = t_c / kHealthStepsPerCollision;
  // the largest Hertz overlap of a collision at v: (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) [m]
  const double delta_v =
      has_speed ? std::pow(15.0 * m_eff * v * v / (16.0 * e_star * std::sqrt(r_eff)), 0.4) : 0.0;
  const double speed_ratio = delta_v / r_min;  // [-]

  std::string step;
  bool step_bad = true;
  if (dt > dt_hertz && dt_hertz <= dt_rayleigh)
    step = fmt::format(
        "time step too large for v = {:.3g} m/s: dt = {:.3g} s, limit {:.3g} s at this speed "
        "(t_c / {:.0f}: a Hertz collision lasts t_c = {:.3g} s, {:.1f} steps; 0.2 T_R = {:.3g} s)",
        v, dt, dt_hertz, kHealthStepsPerCollision, t_c, t_c / dt, dt_rayleigh);
  else if (dt > dt_rayleigh)
    step = fmt::format(
        "time step too large: dt = {:.3g} s exceeds 0.2 T_R = {:.3g} s (Rayleigh time of "
        "R = {:.3g} m, E = {:.3g} Pa, rho = {:.4g} kg/m^3; t_c / {:.0f} = {:.3g} s at "
        "v = {:.3g} m/s)",
        dt, dt_rayleigh, r_min, mi.youngs_modulus, mi.density, kHealthStepsPerCollision, dt_hertz,
        v);
  else {
    step_bad = false;
    step = fmt::format(
        "the time step dt = {:.3g} s is within 0.2 T_R = {:.3g} s and t_c / {:.0f} = {:.3g} s "
        "at v = {:.3g} m/s",
        dt, dt_rayleigh, kHealthStepsPerCollision, dt_hertz, v);
  }
  if (kind == HealthProblem::left_domain) {  // the escape first, the step beside it
    if (v * dt > 0.5 * p.radius[i])
      return fmt::format(
          "it moves {:.3g} m per step, more than half its radius, so it can pass through walls "
          "and particles ({})",
          v * dt, step);
    return fmt::format(
        "it moves at v = {:.3g} m/s through an open side of the domain (no wall stops it): "
        "close the side with a wall or enlarge the domain box ({})",
        v, step);
  }
  if (step_bad)
    return fmt::format(
        "{}; {}", step,
        kind == HealthProblem::overlap
            ? fmt::format("E* = {:.3g} Pa would give a Hertz overlap of {:.3g} of the radius "
                          "at this speed",
                          e_star, speed_ratio)
            : std::string("lower dt (a smaller dt_safety, or an impact_speed at least this "
                          "speed)"));
  switch (kind) {
    case HealthProblem::overlap:
      if (speed_ratio > 0.5 * limits.max_overlap_ratio)
        return fmt::format(
            "contact too soft for the impact speed: E* = {:.3g} Pa at an approach speed v = "
            "{:.3g} m/s gives a "
            "Hertz overlap of {:.3g} of the radius (limit {:.3g}); raise E or lower the speed ({})",
            e_star, v, speed_ratio, limits.max_overlap_ratio, step);
      return fmt::format(
          "a sustained load presses the contact (a heavy hammer, a pressing wall, a tall bed), "
          "not the speed: at v = {:.3g} m/s a Hertz collision would overlap only {:.3g} of the "
          "radius; contact too soft for the load (E* = {:.3g} Pa) ({})",
          v, speed_ratio, e_star, step);
    case HealthProblem::nan:
      if (sim.params.thermal && p.temperature.size() > std::size_t(i) &&
          !std::isfinite(p.temperature[i]) && sim.params.thermal_interval * dt > 0.0 &&
          sim.params.thermal_interval * dt > sim.thermal_step_limit())
        return fmt::format(
            "the thermal step {:.3g} s exceeds the explicit limit {:.3g} s (thermal_interval "
            "or conductance too large; {})",
            sim.params.thermal_interval * dt, sim.thermal_step_limit(), step);
      return fmt::format(
          "{}; look for a zero or non-finite input of this particle or its material (radius, "
          "mass, E, density) or a value set from outside the step",
          step);
    case HealthProblem::left_domain:
      break;
    case HealthProblem::energy_growth:
      return fmt::format(
          "{}; the energy was created by the integration: check the contact stiffness "
          "(E* = {:.3g} Pa) and the damping, or a wall moved from outside the step",
          step, e_star);
  }
  return step;
}

template HealthReference<2> make_health_reference(const Simulation<2>&, const HealthLimits&);
template HealthReference<3> make_health_reference(const Simulation<3>&, const HealthLimits&);
template std::optional<HealthDiagnosis> check_health(const Simulation<2>&, const HealthLimits&,
                                                     HealthReference<2>&);
template std::optional<HealthDiagnosis> check_health(const Simulation<3>&, const HealthLimits&,
                                                     HealthReference<3>&);
template std::string health_likely_cause(const Simulation<2>&, HealthProblem, long, long, int,
                                         double, const HealthLimits&);
template std::string health_likely_cause(const Simulation<3>&, HealthProblem, long, long, int,
                                         double, const HealthLimits&);

}  // namespace tdem
