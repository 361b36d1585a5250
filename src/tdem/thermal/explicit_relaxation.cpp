#include "tdem/thermal/explicit_relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "tdem/core/error.hpp"

namespace tdem {

ExplicitRelaxation::ExplicitRelaxation(ConductanceGraph graph, ExplicitOptions options)
    : RelaxationSolver(std::move(graph)), m_options(options) {
  if (!(m_options.safety > 0.0 && m_options.safety <= 1.0))
    throw NumericalError("explicit relaxation: safety must be in (0, 1], got " +
                         std::to_string(m_options.safety));
  m_step = m_options.safety * m_graph.explicit_step_limit();
}

void ExplicitRelaxation::advance_to(std::vector<double>& temperature, double t_end) {
  check_temperatures(temperature);
  const double span = t_end - m_time;
  if (!(span > 0.0)) return;
  // equal steps, none longer than the nominal one, ending on t_end
  const double count = std::max(1.0, std::ceil(span / m_step * (1.0 - 1e-12)));
  const long steps = static_cast<long>(count);
  const double h = span / count;
  const std::size_t n = m_graph.nodes();
  for (long s = 0; s < steps; ++s) {
    const HeatFlows rates = m_meter.rates(temperature);
    m_graph.heat_rates(temperature, m_rate);
    for (std::size_t i = 0; i < n; ++i)
      if (!m_graph.fixed[i]) temperature[i] += h * m_rate[i] / m_graph.heat_capacity[i];
    m_stats.heat_in.sources += h * rates.sources;
    m_stats.heat_in.walls += h * rates.walls;
    m_stats.heat_in.thermostats += h * rates.thermostats;
  }
  m_stats.steps += steps;
  m_stats.last_step = h;
  m_stats.largest_step = std::max(m_stats.largest_step, h);
  m_time = t_end;
}

}  // namespace tdem
