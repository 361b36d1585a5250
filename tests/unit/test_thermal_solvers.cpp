// The relaxation solvers on small hand-built graphs: against the exact solution of the
// linear ODE system (dense eigendecomposition), their order of accuracy, heat conservation
// and heat booking, exact landing, step growth, fixed nodes, and the two CG backends.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "tdem/core/error.hpp"
#include "tdem/core/rng.hpp"
#include "tdem/thermal/explicit_relaxation.hpp"
#include "tdem/thermal/implicit_relaxation.hpp"
#include "test_thermal_graphs.hpp"

namespace {

using namespace tdem;
using tdem::test::chain;

/// Exact temperatures at time t of C dT/dt = Phi(T) on the free nodes (fixed nodes kept),
/// from the eigendecomposition of C^-1/2 L C^-1/2. L must be nonsingular.
std::vector<double> exact(const ConductanceGraph& g, const std::vector<double>& t0, double t) {
  const std::size_t n = g.nodes();
  std::vector<int> free_index;
  for (std::size_t i = 0; i < n; ++i)
    if (!g.fixed[i]) free_index.push_back(static_cast<int>(i));
  const int m = static_cast<int>(free_index.size());
  std::vector<int> reduced(n, -1);
  for (int r = 0; r < m; ++r) reduced[free_index[r]] = r;
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(m), c(m), x0(m);
  for (int r = 0; r < m; ++r) {
    const int i = free_index[r];
    c[r] = g.heat_capacity[i];
    x0[r] = t0[i];
    l(r, r) += g.boundary_conductance[i];
    b[r] += g.boundary_heat[i] + g.source[i];
    for (std::uint32_t k = g.offsets[i]; k < g.offsets[i + 1]; ++k) {
      const int j = static_cast<int>(g.neighbors[k]);
      l(r, r) += g.conductance[k];
      if (reduced[j] >= 0)
        l(r, reduced[j]) -= g.conductance[k];
      else
        b[r] += g.conductance[k] * t0[j];
    }
  }
  const Eigen::VectorXd steady = l.ldlt().solve(b);
  const Eigen::VectorXd s = c.cwiseSqrt(), s_inv = s.cwiseInverse();
  const Eigen::MatrixXd sym = s_inv.asDiagonal() * l * s_inv.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(sym);
  const Eigen::VectorXd y0 = s.asDiagonal() * (x0 - steady);
  const Eigen::VectorXd decay = (-eig.eigenvalues().array() * t).exp();
  const Eigen::VectorXd y =
      eig.eigenvectors() * decay.asDiagonal() * eig.eigenvectors().transpose() * y0;
  const Eigen::VectorXd x = steady + s_inv.asDiagonal() * y;
  std::vector<double> out = t0;
  for (int r = 0; r < m; ++r) out[free_index[r]] = x[r];
  return out;
}

/// A chain of 8 nodes with unequal capacities and bonds, node 0 held at 350 K, node 7
/// linked to a 280 K wall, a 0.5 W source at node 4; initial temperatures scattered.
struct ChainCase {
  ConductanceGraph graph;
  std::vector<double> t0;
  ChainCase() {
    std::vector<double> c = {1.0, 2.0, 0.5, 1.5, 1.0, 3.0, 0.7, 1.2};  // [J/K]
    graph = chain(c, [](std::uint32_t k) { return 0.2 + 0.1 * k; });   // [W/K]
    graph.fixed[0] = 1;
    graph.boundary_conductance[7] = 0.4;
    graph.boundary_heat[7] = 0.4 * 280.0;
    graph.source[4] = 0.5;
    t0 = {350.0, 300.0, 320.0, 290.0, 310.0, 305.0, 330.0, 300.0};
  }
};

double max_error(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return e;
}

/// Max error at t_end of the implicit scheme with a constant step dt.
double implicit_error(ImplicitScheme scheme, double dt, double t_end) {
  ChainCase cc;
  ImplicitOptions opt;
  opt.scheme = scheme;
  opt.first_step = dt;
  opt.growth = 1.0;
  opt.cg_tolerance = 1e-14;
  ImplicitRelaxation solver(cc.graph, opt);
  std::vector<double> t = cc.t0;
  solver.advance_to(t, t_end);
  return max_error(t, exact(cc.graph, cc.t0, t_end));
}

TEST(ThermalSolvers, ExplicitAndImplicitAgreeWithTheExactChain) {
  ChainCase cc;
  const double t_end = 20.0;  // s; the slowest mode decays over ~10 s
  const std::vector<double> ref = exact(cc.graph, cc.t0, t_end);
  ExplicitRelaxation ex(cc.graph, ExplicitOptions{0.05});
  std::vector<double> te = cc.t0;
  ex.advance_to(te, t_end);
  ImplicitOptions opt;
  opt.first_step = 1e-3;
  opt.growth = 1.005;
  opt.cg_tolerance = 1e-13;
  ImplicitRelaxation im(cc.graph, opt);
  std::vector<double> ti = cc.t0;
  im.advance_to(ti, t_end);
  // temperature differences are O(50 K); both within 0.05 K, and within 0.1 K of each other
  EXPECT_LT(max_error(te, ref), 0.05);
  EXPECT_LT(max_error(ti, ref), 0.05);
  EXPECT_LT(max_error(te, ti), 0.1);
}

TEST(ThermalSolvers, BackwardEulerIsFirstOrderAndBdf2SecondOrder) {
  const double t_end = 4.0;
  const double be1 = implicit_error(ImplicitScheme::backward_euler, 0.02, t_end);
  const double be2 = implicit_error(ImplicitScheme::backward_euler, 0.01, t_end);
  const double bdf1 = implicit_error(ImplicitScheme::bdf2, 0.02, t_end);
  const double bdf2 = implicit_error(ImplicitScheme::bdf2, 0.01, t_end);
  EXPECT_NEAR(be1 / be2, 2.0, 0.1);
  EXPECT_NEAR(bdf1 / bdf2, 4.0, 0.4);
  EXPECT_LT(bdf2, 0.1 * be2);
}

TEST(ThermalSolvers, ImplicitConservesHeatWithAdiabaticBoundaries) {
  // a random network of 300 nodes, random capacities, bonds and temperatures
  Rng rng(5);
  const int n = 300;
  std::vector<double> c(n);
  for (double& v : c) v = rng.uniform(0.1, 2.0);
  ConductanceGraph g = tdem::test::empty_graph(c);
  std::vector<tdem::test::Bond> bonds;
  for (std::uint32_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const auto j = static_cast<std::uint32_t>(rng.uniform(0.0, n - 1e-9));
      if (j != i) bonds.push_back({i, j, rng.uniform(0.01, 1.0)});
    }
  tdem::test::set_bonds(g, bonds);
  std::vector<double> t0(n);
  for (double& v : t0) v = rng.uniform(300.0, 1000.0);
  const double e0 = g.heat_content(t0);
  for (const ImplicitScheme scheme : {ImplicitScheme::backward_euler, ImplicitScheme::bdf2})
    for (const LinearSolver ls : {LinearSolver::jacobi_cg, LinearSolver::eigen_cg}) {
      ImplicitOptions opt;
      opt.scheme = scheme;
      opt.linear_solver = ls;
      opt.growth = 1.2;
      opt.cg_tolerance = 1e-14;
      ImplicitRelaxation solver(g, opt);
      std::vector<double> t = t0;
      solver.advance_to(t, 1e4 * g.explicit_step_limit());
      EXPECT_NEAR(g.heat_content(t) / e0, 1.0, 1e-10);
      EXPECT_EQ(solver.stats().heat_in.total(), 0.0);
      // and it reached equilibrium: all temperatures equal the mean
      double lo = 1e300, hi = -1e300;
      for (const double v : t) lo = std::min(lo, v), hi = std::max(hi, v);
      EXPECT_LT(hi - lo, 1e-6 * e0 / g.heat_content(std::vector<double>(n, 1.0)));
    }
}

TEST(ThermalSolvers, HeatContentChangesByTheBookedInflow) {
  for (int method = 0; method < 3; ++method) {
    ChainCase cc;
    std::unique_ptr<RelaxationSolver> solver;
    if (method == 0) {
      solver = std::make_unique<ExplicitRelaxation>(cc.graph);
    } else {
      ImplicitOptions opt;
      opt.scheme = method == 1 ? ImplicitScheme::backward_euler : ImplicitScheme::bdf2;
      opt.cg_tolerance = 1e-14;
      opt.growth = 1.3;
      solver = std::make_unique<ImplicitRelaxation>(cc.graph, opt);
    }
    std::vector<double> t = cc.t0;
    const double e0 = cc.graph.heat_content(t);
    for (const double t_end : {0.3, 1.0, 7.0, 50.0}) {
      solver->advance_to(t, t_end);
      const HeatFlows& in = solver->stats().heat_in;
      EXPECT_NEAR(cc.graph.heat_content(t) - e0, in.total(), 1e-11 * e0) << method;
      EXPECT_NEAR(in.sources, 0.5 * t_end, 1e-12) << method;  // constant source: exact
      EXPECT_NE(in.walls, 0.0);
      EXPECT_NE(in.thermostats, 0.0);
    }
    EXPECT_EQ(t[0], 350.0);  // the fixed node keeps its temperature
  }
}

TEST(ThermalSolvers, LandsExactlyAndGrowsTheStepGeometrically) {
  ChainCase cc;
  ImplicitOptions opt;
  opt.first_step = 0.01;
  opt.growth = 1.5;
  opt.max_step = 0.2;
  ImplicitRelaxation solver(cc.graph, opt);
  std::vector<double> t = cc.t0;
  solver.advance_to(t, 0.01);
  EXPECT_EQ(solver.stats().steps, 1);
  EXPECT_DOUBLE_EQ(solver.stats().last_step, 0.01);
  EXPECT_DOUBLE_EQ(solver.nominal_step(), 0.015);
  solver.advance_to(t, 0.01 + 0.015 + 0.0225 + 0.03375);  // exactly three more full steps
  EXPECT_EQ(solver.stats().steps, 4);
  EXPECT_DOUBLE_EQ(solver.nominal_step(), 0.03375 * 1.5);
  solver.advance_to(t, solver.time() + 0.01);  // a shortened step leaves it alone
  EXPECT_EQ(solver.stats().steps, 5);
  EXPECT_DOUBLE_EQ(solver.nominal_step(), 0.03375 * 1.5);
  for (const double t_end : {0.1234567, 1.0 / 3.0, 2.0, 2.0000001, 10.0}) {
    solver.advance_to(t, t_end);
    EXPECT_EQ(solver.time(), t_end);
  }
  EXPECT_LE(solver.stats().largest_step, 0.2 * (1 + 1e-12));
  EXPECT_DOUBLE_EQ(solver.nominal_step(), 0.2);

  ExplicitRelaxation ex(cc.graph);
  EXPECT_DOUBLE_EQ(ex.step(), 0.9 * cc.graph.explicit_step_limit());
  std::vector<double> te = cc.t0;
  ex.advance_to(te, 1.0 / 7.0);
  EXPECT_EQ(ex.time(), 1.0 / 7.0);
  EXPECT_LE(ex.stats().largest_step, ex.step());
}

TEST(ThermalSolvers, EigenBackendMatchesMatrixFree) {
  ChainCase cc;
  std::vector<double> results[2];
  long iterations[2];
  for (int k = 0; k < 2; ++k) {
    ImplicitOptions opt;
    opt.linear_solver = k == 0 ? LinearSolver::jacobi_cg : LinearSolver::eigen_cg;
    opt.cg_tolerance = 1e-13;
    ImplicitRelaxation solver(cc.graph, opt);
    results[k] = cc.t0;
    solver.advance_to(results[k], 30.0);
    iterations[k] = solver.stats().cg_iterations;
  }
  EXPECT_LT(max_error(results[0], results[1]), 1e-9);
  EXPECT_GT(iterations[0], 0);
  EXPECT_GT(iterations[1], 0);
}

TEST(ThermalSolvers, FactoryAdvanceThroughAndBadInput) {
  ChainCase cc;
  RelaxationOptions ro;
  ro.method = RelaxationMethod::explicit_euler;
  auto ex = make_relaxation_solver(cc.graph, ro);
  ro.method = RelaxationMethod::implicit;
  auto im = make_relaxation_solver(cc.graph, ro);
  for (RelaxationSolver* s : {ex.get(), im.get()}) {
    std::vector<double> t = cc.t0, seen;
    advance_through(*s, t, {0.0, 0.5, 1.0, 4.0},
                    [&](double time, const std::vector<double>&) { seen.push_back(time); });
    EXPECT_EQ(seen, (std::vector<double>{0.0, 0.5, 1.0, 4.0}));
    EXPECT_EQ(s->time(), 4.0);
    std::vector<double> wrong(3, 300.0);
    EXPECT_THROW(s->advance_to(wrong, 5.0), NumericalError);
  }
  ConductanceGraph bad = cc.graph;
  bad.heat_capacity[3] = 0.0;
  EXPECT_THROW(ImplicitRelaxation{bad}, NumericalError);
}

}  // namespace
