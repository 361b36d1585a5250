#include "tdem/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "tdem/contact/hertz_mindlin.hpp"
#include "tdem/core/error.hpp"
#include <string>

namespace tdem {

namespace {
constexpr double kPi = std::numbers::pi;
}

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
  m_list.build(p.x, p.radius);
  m_wall_history.assign(walls.size(), std::vector<ContactHistory<D>>(n));
  m_wall_conductance.assign(walls.size(), std::vector<double>(n, 0.0));
  m_wall_flux.assign(walls.size(), std::vector<double>(n, 0.0));
  m_wall_force_old.assign(walls.size(), Vec<D>{});
  m_conductance_sum.assign(n, 0.0);
  m_t0 = p.temperature;

  // Gravitational datum: the lowest point of the initial packing along g.
  m_datum = Vec<D>{};
  if (n > 0 && norm2(params.gravity) > 0.0) {
    const Vec<D> g_hat = params.gravity / norm(params.gravity);
    double lowest = std::numeric_limits<double>::lowest();
    for (std::size_t i = 0; i < n; ++i)
      lowest = std::max(lowest, dot(p.x[i], g_hat) + p.radius[i]);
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
  if (m_list.needs_rebuild(p.x, p.radius)) m_list.build(p.x, p.radius);
  compute_forces(0.0);
  m_initial_energy = ledger().total();
}

template <int D>
void Simulation<D>::clear_wall_history() {
  for (auto& h : m_wall_history) std::fill(h.begin(), h.end(), ContactHistory<D>{});
}

template <int D>
void Simulation<D>::step() {
  auto& p = particles;
  const double dt = params.dt;
  const std::size_t n = p.size();

  // First half-kick and drift.
  for (std::size_t i = 0; i < n; ++i) {
    if (p.fixed_motion(i)) continue;
    p.v[i] += (0.5 * dt / p.mass[i]) * p.f[i];
    p.w[i] += (0.5 * dt / p.inertia[i]) * p.torque[i];
    p.x[i] += dt * p.v[i];
  }
  for (std::size_t k = 0; k < walls.size(); ++k) {
    Wall<D>& w = walls[k];
    m_wall_force_old[k] = w.force;
    if (w.mass > 0.0 && !w.held) {
      const double f_along = dot(w.force + w.mass * params.gravity, w.normal);
      w.velocity += (0.5 * dt * f_along / w.mass) * w.normal;
    }
    w.point += dt * w.velocity;
  }

  if (m_list.needs_rebuild(p.x, p.radius)) m_list.build(p.x, p.radius);
  compute_forces(dt);

  // Second half-kick.
  for (std::size_t i = 0; i < n; ++i) {
    if (p.fixed_motion(i)) continue;
    p.v[i] += (0.5 * dt / p.mass[i]) * p.f[i];
    p.w[i] += (0.5 * dt / p.inertia[i]) * p.torque[i];
  }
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
  if (params.thermal && m_steps % params.thermal_interval == 0) {
    update_temperatures(dt * params.thermal_interval);
    if (params.thermal_expansion) apply_thermal_expansion();
  }
}

template <int D>
void Simulation<D>::compute_forces(double dt_history) {
  auto& p = particles;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    p.f[i] = p.mass[i] * params.gravity;
    p.torque[i] = Spin<D>{};
    p.heat_rate[i] = 0.0;
    m_conductance_sum[i] = 0.0;
  }
  m_stats = ContactStats{};
  m_elastic = 0.0;
  pair_kernel(dt_history);
  wall_kernel(dt_history);
}

template <int D>
void Simulation<D>::pair_kernel(double dt) {
  auto& p = particles;
  const auto& offsets = m_list.offsets();
  const auto& partners = m_list.partners();
  auto& history = m_list.history();
  auto& conductance = m_list.conductance();
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
      const std::uint32_t j = partners[k];
      const Vec<D> d = p.x[j] - p.x[i];
      const double dist2 = norm2(d);
      const double r_sum = p.radius[i] + p.radius[j];
      if (dist2 >= r_sum * r_sum) {
        if (history[k].active()) {
          ContactInput<D> in;
          in.n = d / std::sqrt(dist2);
          in.r_i = p.radius[i];
          in.r_j = p.radius[j];
          in.v_rel = p.v[i] - p.v[j];
          in.w_i = p.w[i];
          in.w_j = p.w[j];
          book_release(history[k], in, materials.pair(p.material[i], p.material[j]), i, j,
                       nullptr, dt);
        }
        conductance[k] = 0.0;
        continue;
      }
      const double dist = std::sqrt(dist2);
      ContactInput<D> in;
      in.n = d / dist;
      in.delta = r_sum - dist;
      in.r_i = p.radius[i];
      in.r_j = p.radius[j];
      in.r_eff = in.r_i * in.r_j / r_sum;
      // a held particle acts as infinitely heavy for the damping
      const bool fi = p.fixed_motion(i), fj = p.fixed_motion(j);
      in.m_eff = fi && fj ? p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j])
                 : fi     ? p.mass[j]
                 : fj     ? p.mass[i]
                          : p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
      in.v_rel = p.v[i] - p.v[j];
      in.w_i = p.w[i];
      in.w_j = p.w[j];
      in.i_eff = fi && fj ? 0.0
                 : fi     ? p.inertia[j]
                 : fj     ? p.inertia[i]
                          : p.inertia[i] * p.inertia[j] / (p.inertia[i] + p.inertia[j]);
      const PairParams& pp = materials.pair(p.material[i], p.material[j]);
      const ContactOutput<D> out = evaluate_contact(in, pp, params.contact, history[k], dt);

      p.f[i] += out.force;
      p.f[j] -= out.force;
      p.torque[i] += out.torque_i;
      p.torque[j] += out.torque_j;
      const double q = out.conductance * (p.temperature[i] - p.temperature[j]);  // i -> j [W]
      p.heat_rate[i] -= q;
      p.heat_rate[j] += q;
      conductance[k] = out.conductance;
      m_conductance_sum[i] += out.conductance;
      m_conductance_sum[j] += out.conductance;
      m_elastic += out.elastic_energy;

      book_dissipation(out, pp, i, j, nullptr);
      ++m_stats.particle_contacts;
      m_stats.max_overlap_ratio =
          std::max(m_stats.max_overlap_ratio, in.delta / std::min(in.r_i, in.r_j));
    }
  }
}

template <int D>
void Simulation<D>::wall_kernel(double dt) {
  auto& p = particles;
  const std::size_t n = p.size();
  for (std::size_t k = 0; k < walls.size(); ++k) {
    Wall<D>& w = walls[k];
    w.force = Vec<D>{};
    w.contacts = 0;
    auto& hist = m_wall_history[k];
    auto& wall_h = m_wall_conductance[k];
    auto& wall_q = m_wall_flux[k];
    for (std::size_t i = 0; i < n; ++i) {
      ContactInput<D> in;
      wall_h[i] = 0.0;
      wall_q[i] = 0.0;
      if (!w.touch(p.x[i], p.radius[i], in.delta, in.n)) {
        if (hist[i].active()) {
          in.r_i = p.radius[i];
          in.r_j = 0.0;
          in.v_rel = p.v[i] - w.velocity;
          in.w_i = p.w[i];
          in.w_j = Spin<D>{};
          book_release(hist[i], in, materials.pair(p.material[i], w.material), i, 0, &w, dt);
        }
        continue;
      }
      in.r_i = p.radius[i];
      in.r_j = 0.0;
      in.r_eff = p.radius[i];
      in.m_eff = p.mass[i];
      in.v_rel = p.v[i] - w.velocity;
      in.w_i = p.w[i];
      in.w_j = Spin<D>{};
      in.i_eff = p.fixed_motion(i) ? 0.0 : p.inertia[i];
      const PairParams& pp = materials.pair(p.material[i], w.material);
      const ContactOutput<D> out = evaluate_contact(in, pp, params.contact, hist[i], dt);
      p.f[i] += out.force;
      p.torque[i] += out.torque_i;
      w.force -= out.force;
      ++w.contacts;
      ++m_stats.wall_contacts;
      m_elastic += out.elastic_energy;
      m_stats.max_overlap_ratio = std::max(m_stats.max_overlap_ratio, in.delta / in.r_i);

      // Heat: conduction into the wall by its thermal condition, then the dissipation shares.
      if (w.thermal == WallThermal::fixed_temperature) {
        const double q = out.conductance * (p.temperature[i] - w.temperature);
        p.heat_rate[i] -= q;
        m_conductance_sum[i] += out.conductance;
        wall_h[i] = out.conductance;
      } else if (w.thermal == WallThermal::heat_flux) {
        const double a = std::sqrt(in.r_eff * in.delta) * params.contact.contact_radius_factor;
        const double area = D == 3 ? std::numbers::pi * a * a
                                   : 2.0 * a *
                                         (params.mass_model == MassModel2D::cylinder
                                              ? params.thickness
                                              : 2.0 * p.radius[i]);
        const double q = w.heat_flux * area;
        p.heat_rate[i] += q;
        wall_q[i] = q;
      }
      book_dissipation(out, pp, i, 0, &w);
    }
  }
}

template <int D>
void Simulation<D>::book_dissipation(const ContactOutput<D>& out, const PairParams& pp,
                                     std::size_t i, std::size_t j, Wall<D>* wall) {
  auto& p = particles;
  auto share = [&](double joules) {
    p.heat_pending[i] += pp.heat_share_i * joules;
    if (wall)
      wall->heat += (1.0 - pp.heat_share_i) * joules;
    else
      p.heat_pending[j] += (1.0 - pp.heat_share_i) * joules;
  };
  const double friction_j = out.slip_heat + out.rolling_work;
  if (params.frictional_heat) {
    share(friction_j);
    m_friction_heat += friction_j;
  } else {
    m_dissipated += friction_j;
  }
  if (params.damping_heat) {
    share(out.damping_work);
    m_damping_heat += out.damping_work;
  } else {
    m_dissipated += out.damping_work;
  }
  m_dissipated += out.stiffness_work;
  m_mindlin_work += out.stiffness_work;
}

template <int D>
void Simulation<D>::book_release(ContactHistory<D>& h, const ContactInput<D>& in,
                                 const PairParams& pp, std::size_t i, std::size_t j,
                                 Wall<D>* wall, double dt) {
  ContactOutput<D> out{};
  release_contact(in, h, dt, out.damping_work, out.stiffness_work);
  book_dissipation(out, pp, i, j, wall);
}

template <int D>
void Simulation<D>::update_temperatures(double dt_thermal) {
  auto& p = particles;
  const std::size_t n = p.size();
  const double limit = thermal_step_limit();
  int substeps = 1;
  if (dt_thermal > limit) {
    if (!params.thermal_substep)
      throw NumericalError(
          "thermal step " + std::to_string(dt_thermal) + " s exceeds the explicit stability limit " +
          std::to_string(limit) + " s (min m c / sum H); lower the time step or thermal_interval, "
          "or allow thermal sub-steps");
    substeps = static_cast<int>(std::ceil(dt_thermal / (params.thermal_safety * limit)));
    m_thermal_substeps += substeps;
  }
  const double h = dt_thermal / substeps;
  for (int s = 0; s < substeps; ++s) {
    if (s > 0) conduction_rates_from_graph();
    // walls first, from the same temperatures that produced the particles' heat rates
    for (std::size_t k = 0; k < walls.size(); ++k) {
      Wall<D>& w = walls[k];
      if (w.thermal == WallThermal::fixed_temperature) {
        for (std::size_t i = 0; i < n; ++i)
          w.heat += h * m_wall_conductance[k][i] * (p.temperature[i] - w.temperature);
      } else if (w.thermal == WallThermal::heat_flux) {
        for (std::size_t i = 0; i < n; ++i) w.heat -= h * m_wall_flux[k][i];
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double joules = p.heat_rate[i] * h + (s == 0 ? p.heat_pending[i] : 0.0);
      if (p.fixed_temperature(i)) {
        m_heat_thermostats += joules;
        continue;
      }
      p.temperature[i] += joules / p.heat_capacity[i];
    }
  }
  std::fill(p.heat_pending.begin(), p.heat_pending.end(), 0.0);
}

template <int D>
void Simulation<D>::conduction_rates_from_graph() {
  auto& p = particles;
  const std::size_t n = p.size();
  const auto& offsets = m_list.offsets();
  const auto& partners = m_list.partners();
  const auto& conductance = m_list.conductance();
  std::fill(p.heat_rate.begin(), p.heat_rate.end(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
      const std::uint32_t j = partners[k];
      const double q = conductance[k] * (p.temperature[i] - p.temperature[j]);
      p.heat_rate[i] -= q;
      p.heat_rate[j] += q;
    }
  }
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const Wall<D>& w = walls[k];
    if (w.thermal == WallThermal::fixed_temperature) {
      for (std::size_t i = 0; i < n; ++i)
        p.heat_rate[i] -= m_wall_conductance[k][i] * (p.temperature[i] - w.temperature);
    } else if (w.thermal == WallThermal::heat_flux) {
      for (std::size_t i = 0; i < n; ++i) p.heat_rate[i] += m_wall_flux[k][i];
    }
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
double Simulation<D>::thermal_step_limit() const {
  double limit = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (m_conductance_sum[i] > 0.0)
      limit = std::min(limit, particles.heat_capacity[i] / m_conductance_sum[i]);
  return limit;
}

template <int D>
ConductanceGraph Simulation<D>::conductance_graph() const {
  const auto& p = particles;
  const std::size_t n = p.size();
  const auto& offsets = m_list.offsets();
  const auto& partners = m_list.partners();
  const auto& h = m_list.conductance();
  ConductanceGraph g;
  g.heat_capacity = p.heat_capacity;
  g.boundary_conductance.assign(n, 0.0);
  g.boundary_heat.assign(n, 0.0);
  g.source.assign(n, 0.0);
  g.fixed.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) g.fixed[i] = p.fixed_temperature(i) ? 1 : 0;
  // degree count, then fill both directions of every conducting contact
  std::vector<std::uint32_t> degree(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k)
      if (h[k] > 0.0) {
        ++degree[i];
        ++degree[partners[k]];
      }
  g.offsets.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) g.offsets[i + 1] = g.offsets[i] + degree[i];
  g.neighbors.resize(g.offsets[n]);
  g.conductance.resize(g.offsets[n]);
  std::vector<std::uint32_t> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
      if (h[k] <= 0.0) continue;
      const std::uint32_t j = partners[k];
      g.neighbors[fill[i]] = j;
      g.conductance[fill[i]++] = h[k];
      g.neighbors[fill[j]] = static_cast<std::uint32_t>(i);
      g.conductance[fill[j]++] = h[k];
    }
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const Wall<D>& w = walls[k];
    for (std::size_t i = 0; i < n; ++i) {
      if (w.thermal == WallThermal::fixed_temperature) {
        g.boundary_conductance[i] += m_wall_conductance[k][i];
        g.boundary_heat[i] += m_wall_conductance[k][i] * w.temperature;
      } else if (w.thermal == WallThermal::heat_flux) {
        g.source[i] += m_wall_flux[k][i];
      }
    }
  }
  return g;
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
  return e;
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace tdem
