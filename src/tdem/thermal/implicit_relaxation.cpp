#include "tdem/thermal/implicit_relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "tdem/core/error.hpp"

namespace tdem {

namespace {
std::vector<std::uint8_t> free_nodes(const ConductanceGraph& g) {
  std::vector<std::uint8_t> u(g.nodes());
  for (std::size_t i = 0; i < g.nodes(); ++i) u[i] = g.fixed[i] ? 0 : 1;
  return u;
}
// BDF2 is zero-stable for step ratios below 1 + sqrt(2); steps are capped at this ratio
constexpr double kMaxRatio = 2.0;
}  // namespace

ImplicitRelaxation::ImplicitRelaxation(ConductanceGraph graph, ImplicitOptions options)
    : RelaxationSolver(std::move(graph)),
      m_options(options),
      m_system(m_graph, free_nodes(m_graph), options.linear_solver, options.threads) {
  if (!(m_options.growth >= 1.0))
    throw NumericalError("implicit relaxation: growth must be >= 1, got " +
                         std::to_string(m_options.growth));
  m_nominal = m_options.first_step > 0.0 ? m_options.first_step : m_graph.explicit_step_limit();
  if (!std::isfinite(m_nominal)) m_nominal = m_options.max_step > 0.0 ? m_options.max_step : 1.0;
  if (m_options.max_step > 0.0) m_nominal = std::min(m_nominal, m_options.max_step);
  const std::size_t m = m_system.size();
  m_rhs.assign(m, 0.0);
  m_delta.assign(m, 0.0);
  m_previous_delta.assign(m, 0.0);
  m_older_delta.assign(m, 0.0);
}

void ImplicitRelaxation::advance_to(std::vector<double>& temperature, double t_end) {
  check_temperatures(temperature);
  if (!(t_end > m_time)) return;
  if (m_previous > 0.0 && temperature != m_last) m_previous = m_older = 0.0;  // stale history
  while (m_time < t_end) {
    double h = m_nominal;
    if (m_options.scheme == ImplicitScheme::bdf2 && m_previous > 0.0)
      h = std::min(h, kMaxRatio * m_previous);
    const double remaining = t_end - m_time;
    bool lands = false;
    if (remaining <= h * (1.0 + 1e-9)) {
      h = remaining;
      lands = true;
    } else if (remaining < 2.0 * h) {
      h = 0.5 * remaining;  // no sliver step before the landing
    }
    take_step(temperature, h);
    m_time = lands ? t_end : m_time + h;
    if (h >= m_nominal * (1.0 - 1e-12)) {  // a full step (a landing one may be)
      m_nominal *= m_options.growth;
      if (m_options.max_step > 0.0) m_nominal = std::min(m_nominal, m_options.max_step);
    }
  }
  m_last = temperature;
}

void ImplicitRelaxation::take_step(std::vector<double>& temperature, double h) {
  const auto& nodes = m_system.nodes();
  const auto& cap = m_system.capacity();
  const std::size_t m = nodes.size();
  m_graph.heat_rates(temperature, m_rate);
  const bool bdf2 = m_options.scheme == ImplicitScheme::bdf2 && m_previous > 0.0;
  const double w = m_previous > 0.0 ? h / m_previous : 0.0;
  double shift = 1.0 / h, a0 = 1.0, a2 = 0.0;
  if (bdf2) {
    a0 = (1.0 + 2.0 * w) / (1.0 + w);
    a2 = w * w / (1.0 + w);
    shift = a0 / h;
  }
  for (std::size_t r = 0; r < m; ++r) {
    m_rhs[r] = m_rate[nodes[r]];
    if (bdf2) m_rhs[r] += a2 / h * cap[r] * m_previous_delta[r];
    // initial guess: the rate of the last two steps extrapolated to this one
    if (m_older > 0.0) {
      const double v1 = m_previous_delta[r] / m_previous, v2 = m_older_delta[r] / m_older;
      m_delta[r] = h * (v1 + (v1 - v2) * (h + m_previous) / (m_previous + m_older));
    } else {
      m_delta[r] = m_previous > 0.0 ? w * m_previous_delta[r] : 0.0;
    }
  }
  const CgResult cg =
      m_system.solve(shift, m_rhs, m_delta, m_options.cg_tolerance, m_options.cg_max_iterations,
                     m_system.roundoff_floor(temperature));
  if (!cg.converged)
    throw NumericalError("implicit relaxation: conjugate gradients did not converge at t = " +
                         std::to_string(m_time) + " s, step " + std::to_string(h) + " s (" +
                         std::to_string(cg.iterations) + " iterations, relative residual " +
                         std::to_string(cg.residual) + ")");
  for (std::size_t r = 0; r < m; ++r) temperature[nodes[r]] += m_delta[r];
  m_older_delta.swap(m_previous_delta);
  m_previous_delta.swap(m_delta);
  m_older = m_previous;

  // Heat booked in this step: the flows at the new temperatures times h (backward Euler);
  // for BDF2 the same quadrature its energy balance implies,
  // dE_new = (h Phi(T_new) + a2 dE_old) / a0 (exact for constant sources).
  const HeatFlows rate = m_meter.rates(temperature);
  HeatFlows heat;
  heat.sources = (h * rate.sources + a2 * m_previous_heat.sources) / a0;
  heat.walls = (h * rate.walls + a2 * m_previous_heat.walls) / a0;
  heat.thermostats = (h * rate.thermostats + a2 * m_previous_heat.thermostats) / a0;
  m_stats.heat_in.sources += heat.sources;
  m_stats.heat_in.walls += heat.walls;
  m_stats.heat_in.thermostats += heat.thermostats;
  m_previous_heat = heat;
  m_previous = h;
  ++m_stats.steps;
  m_stats.cg_iterations += cg.iterations;
  m_stats.max_cg_iterations = std::max(m_stats.max_cg_iterations, cg.iterations);
  m_stats.last_step = h;
  m_stats.largest_step = std::max(m_stats.largest_step, h);
}

}  // namespace tdem
