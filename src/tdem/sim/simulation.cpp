#include "tdem/sim/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include "tdem/contact/contact_laws.hpp"
#include "tdem/core/error.hpp"

namespace tdem {

namespace {

/// A particle's heat of one thermal step [J] (flags: its ParticleFlag bits): into its
/// temperature [K] through its heat capacity [J/K], or to the thermostats when it is held
/// at a fixed temperature. The reduction's thermal step and update_temperatures share it.
inline void take_heat(std::uint8_t flags, double joules, double heat_capacity, double& temperature,
                      double& to_thermostats) {
  if (flags & kFixedTemperature)
    to_thermostats += joules;
  else
    temperature += joules / heat_capacity;
}

constexpr double kPi = std::numbers::pi;

}  // namespace

template <int D>
void Simulation<D>::setup() {
  auto& p = particles;
  const std::size_t n = p.size();
  double r_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Material& mat = materials[p.material[i]];
    const double r0 = p.radius0[i];
    if constexpr (D == 2) {
      if (params.mass_model == MassModel2D::cylinder) {
        p.mass[i] = kPi * r0 * r0 * params.thickness * mat.density;
        p.inertia[i] = 0.5 * p.mass[i] * r0 * r0;
      } else {
        p.mass[i] = 4.0 / 3.0 * kPi * r0 * r0 * r0 * mat.density;
        p.inertia[i] = 0.4 * p.mass[i] * r0 * r0;
      }
    } else {
      p.mass[i] = 4.0 / 3.0 * kPi * r0 * r0 * r0 * mat.density;
      p.inertia[i] = 0.4 * p.mass[i] * r0 * r0;
    }
    p.heat_capacity[i] = p.mass[i] * mat.specific_heat;
    r_sum += r0;
  }
  if (params.thermal_expansion) apply_thermal_expansion();
  if (params.skin <= 0.0) params.skin = n > 0 ? 0.25 * r_sum / static_cast<double>(n) : 0.0;
  m_list.set_skin(params.skin);
  // the history's law columns: the most that a law of the run's pairs keeps
  int law_columns = 0;
  for (int a = 0; a < materials.size(); ++a)
    for (int b = 0; b < materials.size(); ++b)
      law_columns = std::max(law_columns, law_info(materials.pair(a, b).law).history);
  m_list.set_law_columns(law_columns);
  m_list.build(p.x, p.radius);
  // the walls' candidates (and their per-slot history, conductance and flux) start empty:
  // compute_forces builds them
  m_wall_candidates.clear();
  m_wall_history.clear();
  m_wall_conductance.clear();
  m_wall_flux.clear();
  m_wall_builds = -1;
  m_wall_force_old.assign(walls.size(), Vec<D>{});
  m_t0 = p.temperature;

  // Gravitational datum: the lowest point of the initial packing along g.
  m_datum = Vec<D>{};
  if (n > 0 && norm2(params.gravity) > 0.0) {
    const Vec<D> g_hat = params.gravity / norm(params.gravity);
    double lowest = std::numeric_limits<double>::lowest();
    for (std::size_t i = 0; i < n; ++i) lowest = std::max(lowest, dot(p.x[i], g_hat) + p.radius[i]);
    m_datum = g_hat * lowest;
  }
  compute_forces(0.0);
  m_initial_energy = ledger().total();
}

template <int D>
void Simulation<D>::rescale_radii(double factor) {
  auto& p = particles;
  const double f3 = D == 3 || params.mass_model == MassModel2D::sphere ? factor * factor * factor
                                                                       : factor * factor;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.radius0[i] *= factor;
    p.radius[i] *= factor;
    p.mass[i] *= f3;
    p.inertia[i] *= f3 * factor * factor;
    p.heat_capacity[i] *= f3;
  }
  m_capacity_builds = -1;  // the thermal limit's bound follows the heat capacities
  if (m_list.needs_rebuild(p.x, p.radius)) m_list.build(p.x, p.radius);
  compute_forces(0.0);
  m_initial_energy = ledger().total();
}

template <int D>
void Simulation<D>::clear_wall_history() {
  // (the candidates stay; the next rebuild drops those that are far and have no history)
  for (auto& h : m_wall_history) std::fill(h.begin(), h.end(), ContactHistory<D>{});
}

template <int D>
void Simulation<D>::step() {
  auto& p = particles;
  const double dt = params.dt;

  // First half-kick and drift, and the pair kernel's records (one pass).
  pack_records(dt);
  for (std::size_t k = 0; k < walls.size(); ++k) {
    Wall<D>& w = walls[k];
    m_wall_force_old[k] = w.force;
    if (w.mass > 0.0 && !w.held) {
      const double f_along = dot(w.force + w.mass * params.gravity, w.normal);
      w.velocity += (0.5 * dt * f_along / w.mass) * w.normal;
    }
    w.point += dt * w.velocity;
  }

  if (m_list_outdated) m_list.build(p.x, p.radius);  // (the test ran in pack_records)
  // with the second half-kick of the particles, and the thermal step when one sub-step
  // within the stability bound makes it
  const bool thermal_due = params.thermal && (m_steps + 1) % params.thermal_interval == 0;
  const double dt_thermal = dt * params.thermal_interval;
  const bool temperatures_updated = compute_forces(dt, true, thermal_due ? dt_thermal : 0.0);

  for (std::size_t k = 0; k < walls.size(); ++k) {
    Wall<D>& w = walls[k];
    if (w.mass > 0.0) {
      if (w.held) continue;
      const double f_along = dot(w.force + w.mass * params.gravity, w.normal);
      w.velocity += (0.5 * dt * f_along / w.mass) * w.normal;
    } else {
      // work done on the particles by a wall in prescribed motion (trapezoidal rule)
      w.work += -0.5 * dt * dot(m_wall_force_old[k] + w.force, w.velocity);
    }
  }

  ++m_steps;
  m_time += dt;
  if (thermal_due) {
    if (!temperatures_updated) update_temperatures(dt_thermal);
    if (params.thermal_expansion) apply_thermal_expansion();
  }
}

template <int D>
int Simulation<D>::thread_count() const {
  if (params.threads > 0) return params.threads;
  // automatic: a parallel region costs microseconds, more than a small system's step
  if (particles.size() < 4096) return 1;
  return std::max(1, omp_get_max_threads());
}

template <int D>
bool Simulation<D>::wall_candidates_valid() const {
  if (m_wall_builds != m_list.builds() || m_wall_candidates.size() != walls.size()) return false;
  const double limit = 0.5 * m_list.skin();
  for (std::size_t k = 0; k < walls.size(); ++k)
    if (!(norm(walls[k].point - m_wall_point_build[k]) <= limit)) return false;
  return true;
}

template <int D>
void Simulation<D>::build_wall_candidates() {
  // Valid while particles move (and grow) by at most skin/2 (the neighbour list's own
  // rebuild test) and each wall by at most skin/2 (wall_candidates_valid).
  const auto& p = particles;
  const std::size_t n = p.size();
  const std::size_t n_walls = walls.size();
  const double skin = m_list.skin();
  // every per-wall vector follows walls (a wall added since the last build starts without
  // candidates)
  m_wall_candidates.resize(n_walls);
  m_wall_history.resize(n_walls);
  m_wall_conductance.resize(n_walls);
  m_wall_flux.resize(n_walls);
  m_wall_point_build.resize(n_walls);
  m_wall_force_old.resize(n_walls);
  std::vector<std::uint32_t> near, fresh;  // (swapped with the walls' lists: reused)
  std::vector<ContactHistory<D>> carried;
  for (std::size_t k = 0; k < n_walls; ++k) {
    const Wall<D>& w = walls[k];
    auto& old = m_wall_candidates[k];
    auto& hist = m_wall_history[k];
    // the particles within R + skin of the wall (the only N-sized work), ascending
    near.clear();
    with_geometry(w.kind, [&]<class G>() {
      for (std::size_t i = 0; i < n; ++i)
        if (!(G::clearance(w, p.x[i]) - p.radius[i] >= skin))
          near.push_back(static_cast<std::uint32_t>(i));
    });
    // merged with the old list (ascending; ids beyond the particles, after a change of the
    // particles, are dropped): a particle of both keeps its history in its new slot, one
    // only of the old list stays while its history is open, one only new starts empty
    const auto old_end =
        old.begin() + static_cast<std::ptrdiff_t>(std::min(old.size(), hist.size()));
    const auto n_old = static_cast<std::size_t>(
        std::lower_bound(old.begin(), old_end, n,
                         [](std::uint32_t id, std::size_t bound) { return id < bound; }) -
        old.begin());
    fresh.clear();
    carried.clear();
    std::size_t a = 0, b = 0;  // next of near, next of old
    while (a < near.size() || b < n_old) {
      if (b == n_old || (a < near.size() && near[a] < old[b])) {
        fresh.push_back(near[a++]);
        carried.push_back(ContactHistory<D>{});
      } else if (a == near.size() || old[b] < near[a]) {
        if (hist[b].active()) {
          fresh.push_back(old[b]);
          carried.push_back(hist[b]);
        }
        ++b;
      } else {  // in both
        fresh.push_back(near[a++]);
        carried.push_back(hist[b++]);
      }
    }
    old.swap(fresh);
    hist.swap(carried);
    m_wall_conductance[k].assign(old.size(), 0.0);
    m_wall_flux[k].assign(old.size(), 0.0);
    m_wall_point_build[k] = w.point;
  }
  m_wall_builds = m_list.builds();
  ++m_candidate_builds;
}

template <int D>
void Simulation<D>::build_wall_entries() {
  // each particle's wall slots, walls ascending (the reduction adds them in this order)
  const std::size_t n = particles.size();
  m_wall_entry_offsets.assign(n + 1, 0);
  for (const auto& c : m_wall_candidates)
    for (const std::uint32_t i : c) ++m_wall_entry_offsets[i + 1];
  for (std::size_t i = 0; i < n; ++i) m_wall_entry_offsets[i + 1] += m_wall_entry_offsets[i];
  m_wall_entry_wall.resize(m_wall_entry_offsets[n]);
  m_wall_entry_slot.resize(m_wall_entry_offsets[n]);
  std::vector<std::uint32_t> fill(m_wall_entry_offsets.begin(), m_wall_entry_offsets.end() - 1);
  for (std::size_t k = 0; k < m_wall_candidates.size(); ++k)
    for (std::size_t s = 0; s < m_wall_candidates[k].size(); ++s) {
      const std::uint32_t e = fill[m_wall_candidates[k][s]]++;
      m_wall_entry_wall[e] = static_cast<std::uint32_t>(k);
      m_wall_entry_slot[e] = static_cast<std::uint32_t>(s);
    }
  m_entry_candidates = m_candidate_builds;
}

template <int D>
void Simulation<D>::count_conducting_slots() {
  // n_i: the list slots of i (as row or partner) and its candidacies with fixed-temperature
  // walls, the contacts that may conduct until the next rebuild
  const auto& p = particles;
  const std::size_t n = p.size();
  std::vector<std::uint32_t>& count = m_slot_count;
  count.assign(n, 0);
  const auto& offsets = m_list.offsets();
  const auto& partners = m_list.partners();
  for (std::size_t i = 0; i < n && i + 1 < offsets.size(); ++i) {
    count[i] += offsets[i + 1] - offsets[i];
    for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) ++count[partners[k]];
  }
  for (std::size_t k = 0; k < walls.size() && k < m_wall_candidates.size(); ++k)
    if (walls[k].thermal == WallThermal::fixed_temperature)
      for (const std::uint32_t i : m_wall_candidates[k]) ++count[i];
  double c_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i)
    if (count[i] > 0) c_min = std::min(c_min, p.heat_capacity[i] / count[i]);
  m_capacity_per_slot = c_min;
  m_capacity_builds = m_list.builds();
  m_capacity_candidates = m_candidate_builds;
}

template <int D>
const std::uint32_t* Simulation<D>::thread_split(int nt) {
  const auto n = static_cast<std::uint64_t>(particles.size());
  if (m_thread_split.size() != static_cast<std::size_t>(nt) + 1 || m_thread_split[nt] != n) {
    m_thread_split.resize(nt + 1);
    for (int t = 0; t <= nt; ++t) m_thread_split[t] = static_cast<std::uint32_t>(n * t / nt);
  }
  return m_thread_split.data();
}

template <int D>
bool Simulation<D>::compute_forces(double dt_history, bool kick, double thermal_dt) {
  auto& p = particles;
  const std::size_t n = p.size();
  const int nt = thread_count();
  // the pair kernel's parts: kPartsPerThread per thread, each thread's own first, then the
  // others' last ones (PartQueues: a core slowed by other work runs fewer), each with its
  // own accumulators, which the reduction adds in part order (results fixed by the thread
  // count)
  const int np = kernel_parts(nt);
  m_threads = nt;
  m_stats = ContactStats{};
  m_elastic = 0.0;
  // the kernels zero the accumulators unless the last reduction left them zero
  m_acc_reusable = std::exchange(m_acc_zero, false) && m_acc.size() == static_cast<std::size_t>(np);
  m_acc.resize(np);
  m_tally.assign(np, Tally{});
  // row split: each thread's particles in parts of equal pair counts (deterministic for a
  // given thread count), and the row of each list slot
  if (m_split_builds != m_list.builds() || m_row_split.size() != static_cast<std::size_t>(np) + 1) {
    const auto& offsets = m_list.offsets();
    m_pair_row.resize(m_list.pairs());
    for (std::size_t i = 0; i < n; ++i)
      std::fill(m_pair_row.begin() + offsets[i], m_pair_row.begin() + offsets[i + 1],
                static_cast<std::uint32_t>(i));
    // thread t's own parts split its particles (thread_split) into equal pair counts
    const std::uint32_t* range = thread_split(nt);
    const int k = np / nt;
    m_row_split.assign(np + 1, 0);
    m_row_split[np] = static_cast<std::uint32_t>(n);
    for (int t = 0; t < nt && n > 0; ++t) {
      const std::uint32_t lo = range[t], hi = range[t + 1];
      const double first = offsets[lo], pairs = static_cast<double>(offsets[hi]) - offsets[lo];
      m_row_split[t * k] = lo;
      for (int j = 1; j < k; ++j) {
        const auto target = static_cast<std::uint32_t>(first + pairs * j / k);
        const auto row = static_cast<std::uint32_t>(
            std::lower_bound(offsets.begin() + lo, offsets.begin() + hi, target) - offsets.begin());
        m_row_split[t * k + j] = std::max(m_row_split[t * k + j - 1], row);
      }
    }
    // the particles each part's accumulators cover: its rows and their partners (j > i),
    // with hi non-decreasing over the parts (so the parts covering a particle are
    // consecutive)
    m_acc_lo.assign(np, 0);
    m_acc_hi.assign(np, 0);
    for (int t = 0; t < np; ++t) {
      std::uint32_t hi = std::max(m_row_split[t + 1], t > 0 ? m_acc_hi[t - 1] : 0u);
      for (std::uint32_t i = m_row_split[t]; i < m_row_split[t + 1]; ++i)
        if (offsets[i + 1] > offsets[i])
          hi = std::max(hi, m_list.partners()[offsets[i + 1] - 1] + 1);
      m_acc_lo[t] = m_row_split[t];
      m_acc_hi[t] = hi;
    }
    m_split_builds = m_list.builds();
  }
  // setup and outside re-evaluations (dt 0) may follow hand-made moves: rebuild the walls'
  // candidates then; in the step they follow the list.
  if (dt_history == 0.0 || !wall_candidates_valid()) build_wall_candidates();
  if (m_entry_candidates != m_candidate_builds) build_wall_entries();
  if (m_capacity_builds != m_list.builds() || m_capacity_candidates != m_candidate_builds)
    count_conducting_slots();
  ++m_evaluations;
  // the vector kernels' constants per material pair (a * n + b), particles and walls alike
  const int n_mat = materials.size();
  m_pair_table.resize(static_cast<std::size_t>(n_mat) * n_mat);
  for (int a = 0; a < n_mat; ++a)
    for (int b = 0; b < n_mat; ++b) m_pair_table[a * n_mat + b] = pair_constants(a, b);
  prepare_walls();
  pair_kernel(dt_history);  // with each thread's wall slots in the same parallel region
  finish_walls();
  const bool temperatures_updated =
      reduce_accumulators(nt, np, kick ? 0.5 * dt_history : 0.0, thermal_dt);
  m_records_current = false;  // until the next pack_records
  return temperatures_updated;
}

template <int D>
void Simulation<D>::book_dissipation(double friction, double damping, double stiffness,
                                     double plastic) {
  // the routing table: each cause's share that became heat to its heat breakdown (the heat
  // itself is in the particles and walls already), the rest to its own account
  const HeatRouting r = params.heat_routing();
  m_friction_heat += r.slip * friction;
  m_dissipated += (1.0 - r.slip) * friction;
  m_damping_heat += r.damping * damping;
  m_dissipated += (1.0 - r.damping) * damping;
  m_dissipated += stiffness;  // (never heat)
  m_mindlin_work += stiffness;
  m_plastic_heat += r.plastic * plastic;
  m_cold_work += (1.0 - r.plastic) * plastic;
}

template <int D>
bool Simulation<D>::reduce_accumulators(int nt, int np, double kick_dt, double thermal_dt) {
  auto& p = particles;
  // the tallies first: the largest conductance decides whether the thermal step of
  // thermal_dt can be made in this pass (one sub-step within the stability bound)
  double elastic = 0.0, friction = 0.0, damping = 0.0, stiffness = 0.0, plastic = 0.0;
  m_conductance_max = 0.0;
  auto add_tally = [&](const Tally& tl) {
    m_conductance_max = std::max(m_conductance_max, tl.max_conductance);
    elastic += tl.elastic;
    friction += tl.friction;
    damping += tl.damping;
    stiffness += tl.stiffness;
    plastic += tl.plastic;
  };
  for (const Tally& tl : m_tally) add_tally(tl);
  for (std::size_t t = 0; t < m_wall_tally.size(); ++t) add_tally(m_wall_tally[t]);
  m_elastic = elastic;
  book_dissipation(friction, damping, stiffness, plastic);
  const double h = thermal_dt > 0.0 && thermal_dt <= thermal_step_bound() ? thermal_dt : 0.0;
  if (h > 0.0) exchange_wall_heat(h);  // (from the temperatures before the update)
  double to_thermostats = 0.0;
  const Vec<D> g = params.gravity;
  const std::uint8_t* flags = p.flags.data();
  const std::uint32_t* acc_lo = m_acc_lo.data();
  const std::uint32_t* acc_hi = m_acc_hi.data();
  const std::uint32_t* split = m_row_split.data();
  const std::uint32_t* entry_offsets = m_wall_entry_offsets.data();
  const std::uint32_t* entry_wall = m_wall_entry_wall.data();
  const std::uint32_t* entry_slot = m_wall_entry_slot.data();
  // raw pointers: through the vectors, every store would make GCC reload their data
  // pointers (a double store may alias them)
  Vec<D>* __restrict f = p.f.data();
  Spin<D>* __restrict torque = p.torque.data();
  Vec<D>* __restrict v = p.v.data();
  Spin<D>* __restrict w = p.w.data();
  double* __restrict heat_rate = p.heat_rate.data();
  double* __restrict heat_pending = p.heat_pending.data();
  double* __restrict temperature = p.temperature.data();
  const double* __restrict heat_capacity = p.heat_capacity.data();
  const double* __restrict mass = p.mass.data();
  const double* __restrict inertia = p.inertia.data();
  thread_split(nt);
  const bool by_parts = passes_by_parts(nt);  // (always, after a pair kernel)
  // the heat to thermostats per slice, summed in slice order after (the same for any
  // assignment of the slices to the threads)
  m_slice_heat.assign(std::max(np, nt), 0.0);
  double* slice_heat = m_slice_heat.data();
#pragma omp parallel num_threads(nt) if (nt > 1)
  {
    const int thread = nt > 1 ? omp_get_thread_num() : 0;
    // each thread the rows of the parts that it ran in the pair kernel
    for (RowSlice sl; next_thread_rows(thread, by_parts, sl);) {
      double heat = 0.0;
      for (std::uint32_t i = sl.lo; i < sl.hi; ++i) {
        // the parts' pair sums, in part order: the part of row i (the slice's, when the
        // slices are the parts) and the earlier ones that reach i (acc_hi is non-decreasing);
        // then the walls'. Zeroes what it read, for the next evaluation (every part's entry
        // for i is read here, once).
        const int last =
            by_parts ? sl.slice
                     : static_cast<int>(std::upper_bound(split + 1, split + np, i) - (split + 1));
        int first = last;
        while (first > 0 && acc_hi[first - 1] > i) --first;
        Acc s{};
        for (int t = first; t <= last; ++t) {
          Acc& a = m_acc[t][i - acc_lo[t]];
          s.add(a);
          a = Acc{};
        }
        for (std::uint32_t e = entry_offsets[i]; e < entry_offsets[i + 1]; ++e)
          s.add(m_wall_acc[entry_wall[e]][entry_slot[e]]);
        const Vec<D> fi = mass[i] * g + s.f;
        f[i] = fi;
        torque[i] = s.torque;
        heat_rate[i] = s.heat_rate;
        heat_pending[i] += s.heat_pending;
        if (kick_dt > 0.0 && !(flags[i] & kFixedMotion)) {  // the step's second half-kick
          v[i] += (kick_dt / mass[i]) * fi;
          w[i] += (kick_dt / inertia[i]) * s.torque;
        }
        if (h > 0.0)  // the thermal step, as update_temperatures makes it with one sub-step
          take_heat(flags[i], s.heat_rate * h + std::exchange(heat_pending[i], 0.0),
                    heat_capacity[i], temperature[i], heat);
      }
      slice_heat[sl.slice] = heat;
    }
  }
  for (const double heat : m_slice_heat) to_thermostats += heat;
  m_acc_zero = true;
  m_heat_thermostats += to_thermostats;
  return h > 0.0;
}

template <int D>
void Simulation<D>::update_temperatures(double dt_thermal) {
  auto& p = particles;
  // a step within the bound needs no pass over the contacts for the exact limit
  const double bound = thermal_step_bound();
  const double limit = dt_thermal <= bound ? bound : thermal_step_limit();
  int substeps = 1;
  if (dt_thermal > limit) {
    if (!params.thermal_substep)
      throw NumericalError("thermal step " + std::to_string(dt_thermal) +
                           " s exceeds the explicit stability limit " + std::to_string(limit) +
                           " s (min m c / sum H); lower the time step or thermal_interval, "
                           "or allow thermal sub-steps");
    substeps = static_cast<int>(std::ceil(dt_thermal / (params.thermal_safety * limit)));
    m_thermal_substeps += substeps;
  }
  const double h = dt_thermal / substeps;
  const int nt = thread_count();
  for (int s = 0; s < substeps; ++s) {
    if (s > 0) conduction_rates_from_graph();
    // walls first, from the same temperatures that produced the particles' heat rates
    exchange_wall_heat(h);
    double to_thermostats = 0.0;
    const std::uint32_t* range = thread_split(nt);
#pragma omp parallel num_threads(nt) if (nt > 1) reduction(+ : to_thermostats)
    {
      const int thread = nt > 1 ? omp_get_thread_num() : 0;
      for (std::uint32_t i = range[thread]; i < range[thread + 1]; ++i) {
        const double pending = s == 0 ? std::exchange(p.heat_pending[i], 0.0) : 0.0;
        take_heat(p.flags[i], p.heat_rate[i] * h + pending, p.heat_capacity[i], p.temperature[i],
                  to_thermostats);
      }
    }
    m_heat_thermostats += to_thermostats;
  }
}

template <int D>
void Simulation<D>::apply_thermal_expansion() {
  auto& p = particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double alpha = materials[p.material[i]].expansion;
    p.radius[i] = p.radius0[i] * (1.0 + alpha * (p.temperature[i] - params.reference_temperature));
  }
}

template <int D>
EnergyLedger Simulation<D>::ledger() const {
  const auto& p = particles;
  EnergyLedger e;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e.kinetic += 0.5 * p.mass[i] * norm2(p.v[i]);
    e.rotational += 0.5 * p.inertia[i] * spin_dot(p.w[i], p.w[i]);
    e.gravitational -= p.mass[i] * dot(params.gravity, p.x[i] - m_datum);
    e.heat_particles += p.heat_capacity[i] * (p.temperature[i] - m_t0[i]) + p.heat_pending[i];
  }
  for (const auto& w : walls) {
    if (w.mass > 0.0) {
      e.hammer_kinetic += 0.5 * w.mass * norm2(w.velocity);
      e.gravitational -= w.mass * dot(params.gravity, w.point - m_datum);
    } else {
      e.wall_work += w.work;
    }
    e.heat_walls += w.heat;
  }
  e.heat_walls += m_external_wall_heat;
  e.elastic = m_elastic;
  e.heat_thermostats = m_heat_thermostats;
  e.dissipated = m_dissipated;
  e.friction_heat = m_friction_heat;
  e.damping_heat = m_damping_heat;
  e.mindlin_work = m_mindlin_work;
  e.plastic_heat = m_plastic_heat;
  e.cold_work = m_cold_work;
  return e;
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace tdem
