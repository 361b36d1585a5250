#include "tdem/thermal/reduced_system.hpp"

#include <omp.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <limits>

namespace tdem {

namespace {
// below this many unknowns the loops run on one thread (fork/join costs more than it saves)
constexpr std::ptrdiff_t kParallelRows = 20000;
}  // namespace

struct ReducedSystem::EigenBackend {
  using Matrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
  Matrix a;
  std::vector<double*> diagonal;  // the diagonal entries inside a
  Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper,
                           Eigen::DiagonalPreconditioner<double>>
      cg;
};

ReducedSystem::ReducedSystem(const ConductanceGraph& graph,
                             const std::vector<std::uint8_t>& unknown, LinearSolver solver,
                             int threads)
    : m_solver(solver), m_threads(threads > 0 ? threads : omp_get_max_threads()) {
  const std::size_t n = graph.nodes();
  std::vector<std::uint32_t> reduced(n, UINT32_MAX);
  for (std::size_t i = 0; i < n; ++i)
    if (unknown[i]) {
      reduced[i] = static_cast<std::uint32_t>(m_nodes.size());
      m_nodes.push_back(static_cast<std::uint32_t>(i));
    }
  const std::size_t m = m_nodes.size();
  m_offsets.assign(m + 1, 0);
  m_diagonal.assign(m, 0.0);
  m_capacity.assign(m, 0.0);
  for (std::size_t r = 0; r < m; ++r) {
    const std::uint32_t i = m_nodes[r];
    double d = graph.boundary_conductance[i];
    for (std::uint32_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      d += graph.conductance[k];
      const std::uint32_t c = reduced[graph.neighbors[k]];
      if (c == UINT32_MAX) continue;
      m_columns.push_back(c);
      m_values.push_back(graph.conductance[k]);
    }
    m_offsets[r + 1] = static_cast<std::uint32_t>(m_columns.size());
    m_diagonal[r] = d;
    m_capacity[r] = graph.heat_capacity[i];
  }
  m_r.resize(m);
  m_z.resize(m);
  m_p.resize(m);
  m_q.resize(m);
  m_inv_diag.resize(m);
  m_a_diag.resize(m);

  if (m_solver == LinearSolver::eigen_cg) {
    m_eigen = std::make_unique<EigenBackend>();
    std::vector<Eigen::Triplet<double, int>> triplets;
    triplets.reserve(m_columns.size() + m);
    for (std::size_t r = 0; r < m; ++r) {
      triplets.emplace_back(static_cast<int>(r), static_cast<int>(r), m_diagonal[r]);
      for (std::uint32_t k = m_offsets[r]; k < m_offsets[r + 1]; ++k)
        triplets.emplace_back(static_cast<int>(r), static_cast<int>(m_columns[k]), -m_values[k]);
    }
    auto& a = m_eigen->a;
    a.resize(static_cast<int>(m), static_cast<int>(m));
    a.setFromTriplets(triplets.begin(), triplets.end());
    a.makeCompressed();
    m_eigen->diagonal.resize(m);
    for (std::size_t r = 0; r < m; ++r)
      m_eigen->diagonal[r] = &a.coeffRef(static_cast<int>(r), static_cast<int>(r));
  }
}

ReducedSystem::~ReducedSystem() = default;
ReducedSystem::ReducedSystem(ReducedSystem&&) noexcept = default;
ReducedSystem& ReducedSystem::operator=(ReducedSystem&&) noexcept = default;

void ReducedSystem::apply(double shift, const std::vector<double>& x,
                          std::vector<double>& y) const {
  const auto m = static_cast<std::ptrdiff_t>(size());
  const bool par = m_threads > 1 && m > kParallelRows;
  y.resize(size());
#pragma omp parallel for schedule(static) num_threads(m_threads) if (par)
  for (std::ptrdiff_t r = 0; r < m; ++r) {
    double s = (shift * m_capacity[r] + m_diagonal[r]) * x[r];
    for (std::uint32_t k = m_offsets[r]; k < m_offsets[r + 1]; ++k)
      s -= m_values[k] * x[m_columns[k]];
    y[r] = s;
  }
}

double ReducedSystem::roundoff_floor(const std::vector<double>& temperature) const {
  double s = 0.0;
  for (std::size_t r = 0; r < size(); ++r) {
    const double q = m_diagonal[r] * temperature[m_nodes[r]];
    s += q * q;
  }
  return 1e-15 * std::sqrt(s);
}

CgResult ReducedSystem::solve(double shift, const std::vector<double>& b, std::vector<double>& x,
                              double tolerance, int max_iterations, double floor) const {
  if (max_iterations <= 0)
    max_iterations = static_cast<int>(std::max<std::size_t>(1000, 2 * size()));
  x.resize(size(), 0.0);
  if (size() == 0) return {0, 0.0, true};
  return m_solver == LinearSolver::eigen_cg
             ? solve_eigen(shift, b, x, tolerance, max_iterations, floor)
             : solve_jacobi(shift, b, x, tolerance, max_iterations, floor);
}

CgResult ReducedSystem::solve_jacobi(double shift, const std::vector<double>& b,
                                     std::vector<double>& x, double tolerance, int max_iterations,
                                     double floor) const {
  const auto m = static_cast<std::ptrdiff_t>(size());
  const bool par = m_threads > 1 && m > kParallelRows;
  auto& r = m_r;
  auto& z = m_z;
  auto& p = m_p;
  auto& q = m_q;
  auto& inv_diag = m_inv_diag;
  auto& a_diag = m_a_diag;
  double b2 = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : b2) num_threads(m_threads) if (par)
  for (std::ptrdiff_t i = 0; i < m; ++i) {
    a_diag[i] = shift * m_capacity[i] + m_diagonal[i];
    inv_diag[i] = 1.0 / a_diag[i];
    b2 += b[i] * b[i];
  }
  if (b2 == 0.0) {
    std::fill(x.begin(), x.end(), 0.0);
    return {0, 0.0, true};
  }
  const double goal2 = std::max(tolerance * tolerance * b2, floor * floor);
  apply(shift, x, q);
  double rz = 0.0, r2 = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : rz, r2) num_threads(m_threads) if (par)
  for (std::ptrdiff_t i = 0; i < m; ++i) {
    r[i] = b[i] - q[i];
    z[i] = inv_diag[i] * r[i];
    p[i] = z[i];
    rz += r[i] * z[i];
    r2 += r[i] * r[i];
  }
  int it = 0;
  while (r2 > goal2 && it < max_iterations) {
    ++it;
    double pq = 0.0;
    // q = A p and p.q in one pass
#pragma omp parallel for schedule(static) reduction(+ : pq) num_threads(m_threads) if (par)
    for (std::ptrdiff_t i = 0; i < m; ++i) {
      double s = a_diag[i] * p[i];
      for (std::uint32_t k = m_offsets[i]; k < m_offsets[i + 1]; ++k)
        s -= m_values[k] * p[m_columns[k]];
      q[i] = s;
      pq += p[i] * s;
    }
    if (!(pq > 0.0)) break;  // breakdown: A not positive definite on this subspace
    const double alpha = rz / pq;
    double rz_new = 0.0;
    r2 = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : rz_new, r2) num_threads(m_threads) if (par)
    for (std::ptrdiff_t i = 0; i < m; ++i) {
      x[i] += alpha * p[i];
      r[i] -= alpha * q[i];
      z[i] = inv_diag[i] * r[i];
      rz_new += r[i] * z[i];
      r2 += r[i] * r[i];
    }
    const double beta = rz_new / rz;
    rz = rz_new;
#pragma omp parallel for schedule(static) num_threads(m_threads) if (par)
    for (std::ptrdiff_t i = 0; i < m; ++i) p[i] = z[i] + beta * p[i];
  }
  return {it, std::sqrt(r2 / b2), r2 <= goal2};
}

CgResult ReducedSystem::solve_eigen(double shift, const std::vector<double>& b,
                                    std::vector<double>& x, double tolerance, int max_iterations,
                                    double floor) const {
  auto& e = *m_eigen;
  for (std::size_t r = 0; r < size(); ++r) *e.diagonal[r] = shift * m_capacity[r] + m_diagonal[r];
  const auto m = static_cast<Eigen::Index>(size());
  Eigen::Map<const Eigen::VectorXd> rhs(b.data(), m);
  Eigen::Map<Eigen::VectorXd> sol(x.data(), m);
  const double b_norm = rhs.norm();
  if (b_norm == 0.0) {
    sol.setZero();
    return {0, 0.0, true};
  }
  e.cg.setTolerance(std::max(tolerance, floor / b_norm));
  e.cg.setMaxIterations(max_iterations);
  e.cg.compute(e.a);
  const Eigen::VectorXd guess = sol;
  const int eigen_threads = Eigen::nbThreads();
  Eigen::setNbThreads(m_threads);
  sol = e.cg.solveWithGuess(rhs, guess);
  Eigen::setNbThreads(eigen_threads);
  return {static_cast<int>(e.cg.iterations()), e.cg.error(), e.cg.info() == Eigen::Success};
}

}  // namespace tdem
