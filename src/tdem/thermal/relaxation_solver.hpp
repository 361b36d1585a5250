#pragma once
// Relaxation-stage solvers (docs/MODEL.md §5.3): they advance the node temperatures on a frozen
// conductance graph. The common interface, the heat accounts every solver keeps, and the
// factory the relaxation stage calls. Formulas: docs/RELAXATION.md.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "tdem/core/archive.hpp"
#include "tdem/thermal/conductance_graph.hpp"
#include "tdem/thermal/reduced_system.hpp"

namespace tdem {

/// Heat that reached the free nodes, by origin [J] (or, from HeatMeter::rates, [W]).
struct HeatFlows {
  double sources = 0.0;      ///< constant inflows graph.source (heat-flux walls, heaters)
  double walls = 0.0;        ///< links to fixed-temperature walls (boundary_conductance)
  double thermostats = 0.0;  ///< bonds to fixed-temperature nodes
  double total() const { return sources + walls + thermostats; }
};

/// Counters of a solver since its construction.
struct RelaxationStats {
  long steps = 0;             ///< time steps taken
  long cg_iterations = 0;     ///< conjugate-gradient iterations, all steps together
  int max_cg_iterations = 0;  ///< the most iterations one step needed
  double last_step = 0.0;     ///< size of the last step [s]
  double largest_step = 0.0;  ///< [s]
  HeatFlows heat_in;          ///< heat delivered to the free nodes so far [J]
};

/// Splits the net inflow of the free nodes into its origins (the internal bonds cancel).
class HeatMeter {
 public:
  explicit HeatMeter(const ConductanceGraph& graph);
  /// Inflow rates at temperatures T [K], in [W].
  HeatFlows rates(const std::vector<double>& temperature) const;

 private:
  struct Link {
    std::uint32_t free_node, fixed_node;
    double conductance;  // [W/K]
  };
  double m_sources = 0.0;  // sum of graph.source over free nodes [W]
  std::vector<std::uint32_t> m_wall_nodes;
  std::vector<double> m_wall_h, m_wall_heat;  // [W/K], [W]
  std::vector<Link> m_links;
};

/// A solver that advances temperatures on a frozen graph, which it keeps a copy of.
class RelaxationSolver {
 public:
  virtual ~RelaxationSolver() = default;
  /// Advances T [K] (one entry per graph node) from time() to t_end [s], landing on t_end
  /// exactly. Fixed nodes keep their temperature. Throws NumericalError when a linear solve
  /// fails to converge.
  virtual void advance_to(std::vector<double>& temperature, double t_end) = 0;
  /// Relaxation time reached so far [s] (starts at 0).
  double time() const { return m_time; }
  const RelaxationStats& stats() const { return m_stats; }
  const ConductanceGraph& graph() const { return m_graph; }

  /// Checkpoints (src/tdem/io/checkpoint_*): the state that evolves as the solver advances
  /// (time, counters, step history). load() expects a solver built on the same graph.
  virtual void save(ArchiveWriter& out) const = 0;
  virtual void load(ArchiveReader& in) = 0;

 protected:
  explicit RelaxationSolver(ConductanceGraph graph);
  void check_temperatures(const std::vector<double>& temperature) const;
  ConductanceGraph m_graph;
  HeatMeter m_meter;
  RelaxationStats m_stats;
  double m_time = 0.0;
};

/// Forward Euler with a constant step: a safety fraction of the stability limit.
struct ExplicitOptions {
  double safety = 0.9;  ///< step = safety * min_i C_i / (sum_j H_ij + H_boundary,i) [-], (0, 1]
};

/// How the implicit solver discretises time.
enum class ImplicitScheme {
  backward_euler,  ///< first order, L-stable, never overshoots (default)
  bdf2             ///< variable-step BDF2: second order, A-stable; first step backward Euler
};

struct ImplicitOptions {
  ImplicitScheme scheme = ImplicitScheme::backward_euler;
  double first_step = 0.0;      ///< first step [s]; 0 = the graph's explicit stability limit
  double growth = 1.05;         ///< the nominal step grows by this factor per full step [-], >= 1
  double max_step = 0.0;        ///< cap on the step [s]; 0 = none
  double cg_tolerance = 1e-10;  ///< per step: ||rhs - A dT|| <= tol ||rhs|| [-]
  int cg_max_iterations = 0;    ///< per step; 0 = max(1000, 2 N)
  LinearSolver linear_solver = LinearSolver::jacobi_cg;
  /// OpenMP threads of the linear solves: 1 = serial, reproducible (default); 0 = all.
  int threads = 1;
};

enum class RelaxationMethod { explicit_euler, implicit };

struct RelaxationOptions {
  RelaxationMethod method = RelaxationMethod::implicit;
  ExplicitOptions explicit_options;
  ImplicitOptions implicit_options;
};

/// The solver the options ask for, owning its copy of the graph.
std::unique_ptr<RelaxationSolver> make_relaxation_solver(ConductanceGraph graph,
                                                         const RelaxationOptions& options);

/// Advances T through every time of `times` (increasing, in [s]) and calls
/// on_sample(t, T) at each: the probe sampling loop of the relaxation stage.
void advance_through(RelaxationSolver& solver, std::vector<double>& temperature,
                     const std::vector<double>& times,
                     const std::function<void(double, const std::vector<double>&)>& on_sample);

}  // namespace tdem
