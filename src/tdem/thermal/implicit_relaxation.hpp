#pragma once
// Implicit relaxation on a frozen conductance graph (docs/MODEL.md §5.3). Backward Euler,
//   (C/dt + L) dT = Phi(T_old),   T_new = T_old + dT,
// the increment form of (C/dt + L) T_new = C/dt T_old + b, with L the Laplacian of the
// free nodes (fixed nodes eliminated: their coupling sits in Phi) and Phi the net heat
// inflow. Optional variable-step BDF2 (ratio w = dt/dt_prev, a0 = (1+2w)/(1+w),
// a2 = w^2/(1+w)):
//   (a0 C/dt + L) dT = Phi(T_old) + a2 C/dt (T_old - T_older).
// Each system is solved by conjugate gradients. The nominal step starts at first_step and
// grows by `growth` after every full step, up to max_step; a step is shortened to land
// exactly on the end time of advance_to (a remainder under two steps is split in halves),
// and a shortened step leaves the nominal step as it was.
#include <vector>

#include "tdem/thermal/reduced_system.hpp"
#include "tdem/thermal/relaxation_solver.hpp"

namespace tdem {

class ImplicitRelaxation : public RelaxationSolver {
 public:
  explicit ImplicitRelaxation(ConductanceGraph graph, ImplicitOptions options = {});
  /// BDF2 continues from the previous step when T is the vector the last call left; any
  /// other T (changed by the caller) restarts it with a backward-Euler step.
  void advance_to(std::vector<double>& temperature, double t_end) override;
  /// The nominal step the next full step will take [s].
  double nominal_step() const { return m_nominal; }
  void save(ArchiveWriter& out) const override {
    const_cast<ImplicitRelaxation*>(this)->persist(out);
  }
  void load(ArchiveReader& in) override { persist(in); }

 private:
  void take_step(std::vector<double>& temperature, double h);
  template <class Archive>
  void persist(Archive& ar) {
    ar(m_stats, m_time, m_nominal, m_previous, m_older, m_previous_heat, m_rate, m_rhs, m_delta,
       m_previous_delta, m_older_delta, m_last);
  }

  ImplicitOptions m_options;
  ReducedSystem m_system;
  double m_nominal;           // [s]
  double m_previous = 0.0;    // last step taken [s]; 0: no history
  double m_older = 0.0;       // the step before it [s]; 0: none
  HeatFlows m_previous_heat;  // heat booked in the last step [J]
  std::vector<double> m_rate, m_rhs, m_delta, m_previous_delta, m_older_delta;  // reduced
  std::vector<double> m_last;  // T left by the last call (BDF2 history check) [K]
};

}  // namespace tdem
