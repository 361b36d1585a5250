#include "tdem/sim/probe.hpp"

#include <cmath>
#include <limits>

#include "tdem/core/error.hpp"

namespace tdem {

template <int D>
Probe Probe::at_point(std::string name, const ParticleStore<D>& p, const Vec<D>& point) {
  if (p.size() == 0) throw InputError("", 0, "probe." + name, "there are no particles");
  std::vector<std::uint32_t> members;
  std::uint32_t nearest = 0;
  double best = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double gap = norm(p.x[i] - point) - p.radius[i];  // < 0 inside [m]
    if (gap <= 0.0) members.push_back(static_cast<std::uint32_t>(i));
    if (gap < best) {
      best = gap;
      nearest = static_cast<std::uint32_t>(i);
    }
  }
  if (members.empty()) members.push_back(nearest);
  return of_particles(std::move(name), std::move(members), p.heat_capacity);
}

template <int D>
Probe Probe::in_box(std::string name, const ParticleStore<D>& p, const Vec<D>& lo,
                    const Vec<D>& hi) {
  std::vector<std::uint32_t> members;
  for (std::size_t i = 0; i < p.size(); ++i) {
    bool inside = true;
    for (int d = 0; d < D && inside; ++d) inside = p.x[i][d] >= lo[d] && p.x[i][d] <= hi[d];
    if (inside) members.push_back(static_cast<std::uint32_t>(i));
  }
  if (members.empty())
    throw InputError("", 0, "probe." + name, "the box contains no particle centre");
  return of_particles(std::move(name), std::move(members), p.heat_capacity);
}

Probe Probe::of_particles(std::string name, std::vector<std::uint32_t> members,
                          const std::vector<double>& heat_capacity) {
  Probe pr;
  pr.m_name = std::move(name);
  pr.m_members = std::move(members);
  for (const std::uint32_t i : pr.m_members) pr.m_total += heat_capacity[i];
  if (pr.m_members.empty() || !(pr.m_total > 0.0))
    throw InputError("", 0, "probe." + pr.m_name,
                     "the probe has no particles with heat capacity (call after setup)");
  pr.m_weight.reserve(pr.m_members.size());
  for (const std::uint32_t i : pr.m_members) pr.m_weight.push_back(heat_capacity[i] / pr.m_total);
  return pr;
}

double Probe::temperature(const std::vector<double>& t) const {
  double s = 0.0;
  for (std::size_t k = 0; k < m_members.size(); ++k) s += m_weight[k] * t[m_members[k]];
  return s;
}

void ProbeSet::add(Probe probe) {
  m_probes.push_back(std::move(probe));
  m_series.emplace_back(m_times.size(), std::numeric_limits<double>::quiet_NaN());
}

void ProbeSet::sample(double t, const std::vector<double>& temperature) {
  m_times.push_back(t);
  for (std::size_t k = 0; k < m_probes.size(); ++k)
    m_series[k].push_back(m_probes[k].temperature(temperature));
}

std::vector<double> ProbeSet::rise(std::size_t k) const {
  std::vector<double> r = m_series[k];
  if (r.empty()) return r;
  const double t0 = r.front();
  for (double& v : r) v -= t0;
  return r;
}

namespace {
void check_grid(double t_first, double t_last, double spacing, const char* what) {
  if (!(spacing > 0.0) || !(t_last >= t_first) || !std::isfinite(t_last))
    throw InputError("", 0, what, "needs t_first <= t_last and a positive spacing");
}
}  // namespace

std::vector<double> log_time_grid(double t_first, double t_last, double points_per_decade) {
  check_grid(t_first, t_last, points_per_decade, "log_time_grid");
  if (!(t_first > 0.0)) throw InputError("", 0, "log_time_grid", "t_first must be > 0");
  std::vector<double> grid;
  for (long k = 0;; ++k) {
    const double t = t_first * std::pow(10.0, static_cast<double>(k) / points_per_decade);
    if (t >= t_last * (1.0 - 1e-9)) break;
    grid.push_back(t);
  }
  grid.push_back(t_last);
  return grid;
}

std::vector<double> linear_time_grid(double t_first, double t_last, double interval) {
  check_grid(t_first, t_last, interval, "linear_time_grid");
  std::vector<double> grid;
  for (long k = 0;; ++k) {
    const double t = t_first + static_cast<double>(k) * interval;
    if (t >= t_last - 1e-9 * interval) break;
    grid.push_back(t);
  }
  grid.push_back(t_last);
  return grid;
}

template Probe Probe::at_point<2>(std::string, const ParticleStore<2>&, const Vec2&);
template Probe Probe::at_point<3>(std::string, const ParticleStore<3>&, const Vec3&);
template Probe Probe::in_box<2>(std::string, const ParticleStore<2>&, const Vec2&, const Vec2&);
template Probe Probe::in_box<3>(std::string, const ParticleStore<3>&, const Vec3&, const Vec3&);

}  // namespace tdem
