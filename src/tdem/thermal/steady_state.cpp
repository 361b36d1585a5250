#include "tdem/thermal/steady_state.hpp"

#include <string>

#include "tdem/core/error.hpp"

namespace tdem {

namespace {
/// Free nodes connected (through free nodes) to a fixed node or a fixed-temperature wall.
std::vector<std::uint8_t> anchored_nodes(const ConductanceGraph& g) {
  const std::size_t n = g.nodes();
  std::vector<std::uint8_t> mark(n, 0);
  std::vector<std::uint32_t> stack;
  for (std::size_t i = 0; i < n; ++i) {
    if (g.fixed[i]) continue;
    bool anchor = g.boundary_conductance[i] > 0.0;
    for (std::uint32_t k = g.offsets[i]; k < g.offsets[i + 1] && !anchor; ++k)
      anchor = g.fixed[g.neighbors[k]] && g.conductance[k] > 0.0;
    if (anchor && !mark[i]) {
      mark[i] = 1;
      stack.push_back(static_cast<std::uint32_t>(i));
    }
  }
  while (!stack.empty()) {
    const std::uint32_t i = stack.back();
    stack.pop_back();
    for (std::uint32_t k = g.offsets[i]; k < g.offsets[i + 1]; ++k) {
      const std::uint32_t j = g.neighbors[k];
      if (!g.fixed[j] && !mark[j] && g.conductance[k] > 0.0) {
        mark[j] = 1;
        stack.push_back(j);
      }
    }
  }
  return mark;
}
}  // namespace

SteadyStateResult solve_steady_state(const ConductanceGraph& graph,
                                     std::vector<double>& temperature,
                                     const SteadyStateOptions& options) {
  if (temperature.size() != graph.nodes())
    throw NumericalError("steady state: " + std::to_string(temperature.size()) +
                         " temperatures for a graph of " + std::to_string(graph.nodes()) +
                         " nodes");
  const std::vector<std::uint8_t> unknown = anchored_nodes(graph);
  const ReducedSystem system(graph, unknown, options.linear_solver, options.threads);
  SteadyStateResult result;
  result.solved_nodes = system.size();
  for (std::size_t i = 0; i < graph.nodes(); ++i)
    if (!graph.fixed[i] && !unknown[i]) ++result.floating_nodes;
  std::vector<double> rate, rhs(system.size()), delta(system.size(), 0.0);
  graph.heat_rates(temperature, rate);
  for (std::size_t r = 0; r < system.size(); ++r) rhs[r] = rate[system.nodes()[r]];
  const CgResult cg = system.solve(0.0, rhs, delta, options.cg_tolerance, options.cg_max_iterations,
                                   system.roundoff_floor(temperature));
  if (!cg.converged)
    throw NumericalError("steady state: conjugate gradients did not converge (" +
                         std::to_string(cg.iterations) + " iterations, relative residual " +
                         std::to_string(cg.residual) + ")");
  for (std::size_t r = 0; r < system.size(); ++r) temperature[system.nodes()[r]] += delta[r];
  result.cg_iterations = cg.iterations;
  result.residual = cg.residual;
  return result;
}

}  // namespace tdem
