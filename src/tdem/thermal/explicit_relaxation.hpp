#pragma once
// Forward-Euler relaxation on a frozen conductance graph (docs/MODEL.md §4 Eq. (6), §5.3):
//   T_i += dt / C_i * Phi_i(T),  Phi_i = s_i + Hb_i (T_wall - T_i) + sum_j H_ij (T_j - T_i),
// with a constant step dt = safety * min_i C_i / (sum_j H_ij + Hb_i), shortened evenly so
// that every advance_to lands on its end time exactly.
#include <vector>

#include "tdem/thermal/relaxation_solver.hpp"

namespace tdem {

class ExplicitRelaxation : public RelaxationSolver {
 public:
  explicit ExplicitRelaxation(ConductanceGraph graph, ExplicitOptions options = {});
  void advance_to(std::vector<double>& temperature, double t_end) override;
  /// The nominal step safety * explicit_step_limit() [s] (+inf when nothing conducts).
  double step() const { return m_step; }
  void save(ArchiveWriter& out) const override { out(m_stats, m_time); }
  void load(ArchiveReader& in) override { in(m_stats, m_time); }

 private:
  ExplicitOptions m_options;
  double m_step;
  std::vector<double> m_rate;  // [W]
};

}  // namespace tdem
