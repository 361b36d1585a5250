#pragma once
// The linear system of the unknown nodes of a conductance graph, shared by the implicit and
// steady-state solvers. Nodes not unknown (fixed nodes, or nodes excluded by the caller)
// keep their temperature: their coupling moves to the right-hand side, which the solvers
// build from the heat rates of the full graph (increment form, see docs/RELAXATION.md).
//
//   A(s) x = s C x + L x,   (L x)_i = d_i x_i - sum_{j unknown} H_ij x_j,
//   d_i = H_boundary,i + sum_{all j} H_ij,
//
// s [1/s] is the shift of the time discretisation (1/dt for backward Euler, 0 for the
// steady state); C the heat capacities [J/K]. A is symmetric positive definite when s > 0,
// or when every unknown connected component touches a node that keeps its temperature.
#include <cstdint>
#include <memory>
#include <vector>

#include "tdem/thermal/conductance_graph.hpp"

namespace tdem {

/// How the linear systems are solved.
enum class LinearSolver {
  jacobi_cg,  ///< matrix-free conjugate gradients over the CSR, Jacobi preconditioner
  eigen_cg    ///< Eigen::SparseMatrix + Eigen::ConjugateGradient (diagonal preconditioner)
};

/// Outcome of one linear solve.
struct CgResult {
  int iterations = 0;
  double residual = 0.0;  ///< final ||b - A x|| / ||b|| [-] (recursive residual)
  bool converged = false;
};

class ReducedSystem {
 public:
  /// unknown[i] = 1 for the graph nodes that become unknowns. threads: OpenMP threads of
  /// the solves (1 = serial and bitwise reproducible; <= 0 = omp_get_max_threads()).
  /// Use more than one only on cores nothing else is using: OpenMP barriers stall badly
  /// when the threads share cores with other busy processes.
  ReducedSystem(const ConductanceGraph& graph, const std::vector<std::uint8_t>& unknown,
                LinearSolver solver = LinearSolver::jacobi_cg, int threads = 1);
  ~ReducedSystem();
  ReducedSystem(ReducedSystem&&) noexcept;
  ReducedSystem& operator=(ReducedSystem&&) noexcept;

  std::size_t size() const { return m_nodes.size(); }
  int threads() const { return m_threads; }
  /// Graph node of every unknown, in the order of the reduced vectors.
  const std::vector<std::uint32_t>& nodes() const { return m_nodes; }
  /// Heat capacity C of every unknown [J/K].
  const std::vector<double>& capacity() const { return m_capacity; }

  /// y = A(shift) x.
  void apply(double shift, const std::vector<double>& x, std::vector<double>& y) const;

  /// Solves A(shift) x = b until ||b - A x|| <= max(tolerance ||b||, floor); x holds the
  /// initial guess on entry. floor [W] is the round-off level of the right-hand side (see
  /// roundoff_floor). max_iterations <= 0 means max(1000, 2 size()).
  CgResult solve(double shift, const std::vector<double>& b, std::vector<double>& x,
                 double tolerance, int max_iterations, double floor = 0.0) const;

  /// Round-off level of heat rates computed at temperatures T [K] (graph-indexed):
  /// 1e-15 ||d_i T_i|| [W]. A residual below it carries no information.
  double roundoff_floor(const std::vector<double>& temperature) const;

 private:
  CgResult solve_jacobi(double shift, const std::vector<double>& b, std::vector<double>& x,
                        double tolerance, int max_iterations, double floor) const;
  CgResult solve_eigen(double shift, const std::vector<double>& b, std::vector<double>& x,
                       double tolerance, int max_iterations, double floor) const;

  LinearSolver m_solver;
  int m_threads = 1;
  std::vector<std::uint32_t> m_nodes;    // reduced -> graph index
  std::vector<std::uint32_t> m_offsets;  // CSR of the unknown-unknown couplings
  std::vector<std::uint32_t> m_columns;  // reduced column index
  std::vector<double> m_values;          // H_ij [W/K]
  std::vector<double> m_diagonal;        // d_i [W/K]
  std::vector<double> m_capacity;        // C_i [J/K]
  // CG work vectors, reused between solves
  mutable std::vector<double> m_r, m_z, m_p, m_q, m_inv_diag, m_a_diag;
  struct EigenBackend;
  std::unique_ptr<EigenBackend> m_eigen;
};

}  // namespace tdem
