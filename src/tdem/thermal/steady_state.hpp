#pragma once
// Steady state of a conductance graph: Phi(T) = 0 on the free nodes, i.e. L T = b with the
// fixed nodes as Dirichlet values (docs/MODEL.md §1: effective conductivity of a packing).
// Solved in increment form L dT = Phi(T) by conjugate gradients. Free nodes of a connected
// component that touches neither a fixed node nor a fixed-temperature wall have no unique
// steady state: they are left as they are and counted as floating.
#include <cstddef>
#include <vector>

#include "tdem/thermal/conductance_graph.hpp"
#include "tdem/thermal/reduced_system.hpp"

namespace tdem {

struct SteadyStateOptions {
  double cg_tolerance = 1e-12;  ///< ||Phi(T)|| after / before, on the solved nodes [-]
  int cg_max_iterations = 0;    ///< 0 = max(1000, 2 N)
  LinearSolver linear_solver = LinearSolver::jacobi_cg;
  int threads = 1;  ///< OpenMP threads of the solve: 1 = serial (default); 0 = all
};

struct SteadyStateResult {
  int cg_iterations = 0;
  double residual = 0.0;           ///< final relative residual [-]
  std::size_t solved_nodes = 0;    ///< free nodes anchored to a fixed temperature
  std::size_t floating_nodes = 0;  ///< free nodes left unchanged (no anchor)
};

/// Replaces the free nodes' temperatures T [K] by the steady state; fixed nodes keep theirs.
/// Throws NumericalError when CG does not converge.
SteadyStateResult solve_steady_state(const ConductanceGraph& graph,
                                     std::vector<double>& temperature,
                                     const SteadyStateOptions& options = {});

}  // namespace tdem
