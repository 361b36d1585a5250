#include "tdem/thermal/relaxation_solver.hpp"

#include <cmath>
#include <string>

#include "tdem/core/error.hpp"
#include "tdem/thermal/explicit_relaxation.hpp"
#include "tdem/thermal/implicit_relaxation.hpp"

namespace tdem {

HeatMeter::HeatMeter(const ConductanceGraph& graph) {
  for (std::size_t i = 0; i < graph.nodes(); ++i) {
    if (graph.fixed[i]) continue;
    m_sources += graph.source[i];
    if (graph.boundary_conductance[i] != 0.0 || graph.boundary_heat[i] != 0.0) {
      m_wall_nodes.push_back(static_cast<std::uint32_t>(i));
      m_wall_h.push_back(graph.boundary_conductance[i]);
      m_wall_heat.push_back(graph.boundary_heat[i]);
    }
    for (std::uint32_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k)
      if (graph.fixed[graph.neighbors[k]])
        m_links.push_back(
            {static_cast<std::uint32_t>(i), graph.neighbors[k], graph.conductance[k]});
  }
}

HeatFlows HeatMeter::rates(const std::vector<double>& t) const {
  HeatFlows f;
  f.sources = m_sources;
  for (std::size_t k = 0; k < m_wall_nodes.size(); ++k)
    f.walls += m_wall_heat[k] - m_wall_h[k] * t[m_wall_nodes[k]];
  for (const Link& l : m_links) f.thermostats += l.conductance * (t[l.fixed_node] - t[l.free_node]);
  return f;
}

RelaxationSolver::RelaxationSolver(ConductanceGraph graph)
    : m_graph(std::move(graph)), m_meter(m_graph) {
  for (std::size_t i = 0; i < m_graph.nodes(); ++i)
    if (!m_graph.fixed[i] && !(m_graph.heat_capacity[i] > 0.0))
      throw NumericalError("relaxation: node " + std::to_string(i) +
                           " is free but has no heat capacity (m c = " +
                           std::to_string(m_graph.heat_capacity[i]) + " J/K)");
}

void RelaxationSolver::check_temperatures(const std::vector<double>& temperature) const {
  if (temperature.size() != m_graph.nodes())
    throw NumericalError("relaxation: " + std::to_string(temperature.size()) +
                         " temperatures for a graph of " + std::to_string(m_graph.nodes()) +
                         " nodes");
}

std::unique_ptr<RelaxationSolver> make_relaxation_solver(ConductanceGraph graph,
                                                         const RelaxationOptions& options) {
  if (options.method == RelaxationMethod::explicit_euler)
    return std::make_unique<ExplicitRelaxation>(std::move(graph), options.explicit_options);
  return std::make_unique<ImplicitRelaxation>(std::move(graph), options.implicit_options);
}

void advance_through(RelaxationSolver& solver, std::vector<double>& temperature,
                     const std::vector<double>& times,
                     const std::function<void(double, const std::vector<double>&)>& on_sample) {
  for (const double t : times) {
    if (t > solver.time()) solver.advance_to(temperature, t);
    if (on_sample) on_sample(t, temperature);
  }
}

}  // namespace tdem
