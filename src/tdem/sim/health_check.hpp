#pragma once
// The run's health check (issue #7, "Numerical trouble"): non-finite values, runaway
// overlaps, energy the ledger cannot account for and particles that left the domain. A
// HealthMonitor is made at the start of a stage (it keeps the reference values: domain box,
// ledger reference and energy scale) and asked after every step; it checks every
// HealthLimits::interval steps and whenever check() is called (stage ends). A problem comes
// back as a HealthDiagnosis whose message() names the particle, the place, the step and the
// likely cause; the caller writes a checkpoint and stops with exit code 3 (kExitNumerical).
// docs/RELIABILITY.md describes the checks and their defaults.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "tdem/sim/health_limits.hpp"
#include "tdem/sim/simulation.hpp"

namespace tdem {

/// The kinds of numerical trouble.
enum class HealthProblem {
  nan,            ///< a non-finite position, velocity, spin, force, torque, temperature, ...
  overlap,        ///< overlap / smaller radius above HealthLimits::max_overlap_ratio
  energy_growth,  ///< closure error grew beyond HealthLimits::energy_growth of the scale
  left_domain     ///< a particle centre outside the domain box
};
/// "nan", "overlap", "energy_growth" or "left_domain".
const char* health_problem_name(HealthProblem kind);

/// One problem found, with everything the message needs. Vectors have `dimension`
/// components (2 or 3); the rest is 0.
struct HealthDiagnosis {
  HealthProblem kind = HealthProblem::nan;
  int dimension = 3;
  long step = 0;                     ///< Simulation::step_count() when found
  double time = 0.0;                 ///< simulated time [s]
  long index = -1;                   ///< particle index (-1: the problem is a wall's)
  std::int64_t id = -1;              ///< the particle's user id (ParticleStore::id)
  std::array<double, 3> position{};  ///< [m]
  std::array<double, 3> velocity{};  ///< [m/s]
  double radius = 0.0;               ///< [m]
  long other_index = -1;             ///< overlap: the partner particle (-1: a wall or none)
  std::int64_t other_id = -1;
  int wall = -1;  ///< overlap with / non-finite state of this wall (-1: none)
  std::string wall_name;
  std::string field;   ///< nan: the non-finite fields, e.g. "force, velocity"
  double value = 0.0;  ///< the offending value (overlap ratio, growth ratio, distance [m])
  double limit = 0.0;  ///< the limit it broke (same unit)
  std::array<double, 3> box_lo{}, box_hi{};  ///< left_domain: the domain box [m]
  double energy_growth = 0.0;  ///< energy_growth: closure error growth in the stage [J]
  double energy_scale = 0.0;   ///< energy_growth: the ledger scale it is measured on [J]
  std::string likely_cause;    ///< computed from the state: time step, stiffness, speed

  /// One paragraph of three lines: the summary ("numerical trouble at step 1234 (t = ... s):
  /// particle id 17 at (x, y, z) m ..."), the check and the particle's state, the likely
  /// cause. For stderr and the run log.
  std::string message() const;
};

/// The values a stage's checks compare with, taken at the stage start.
template <int D>
struct HealthReference {
  Vec<D> lo{}, hi{};            ///< domain box [m]
  double initial_energy = 0.0;  ///< sim.initial_energy() when taken [J]
  double closure = 0.0;         ///< sim.closure_error() when taken [J]
  double energy_scale = 0.0;    ///< largest ledger scale seen so far [J]
};

/// The reference of a stage starting now (domain box from `limits`).
template <int D>
HealthReference<D> make_health_reference(const Simulation<D>& sim, const HealthLimits& limits);

/// All checks now, in the order nan, left_domain, overlap, energy_growth; the first problem
/// found (nan: the lowest index; the others: the worst particle). Updates the energy scale
/// of `ref` and follows a ledger reference reset (Simulation::reset_ledger_reference,
/// rescale_radii) by measuring growth from that reset on.
template <int D>
std::optional<HealthDiagnosis> check_health(const Simulation<D>& sim, const HealthLimits& limits,
                                            HealthReference<D>& ref);

/// The likely cause of trouble at particle i (with partner j >= 0, or wall w >= 0, or
/// neither) moving at relative speed v [m/s]: the time step against 0.2 T_R and t_c(v)/50,
/// and for overlaps the Hertz overlap expected at v against the limit.
template <int D>
std::string health_likely_cause(const Simulation<D>& sim, HealthProblem kind, long i, long j, int w,
                                double v, const HealthLimits& limits);

/// A stage's health monitor: construct at the stage start, call after_step() after every
/// step (cheap unless a check is due) and check() at the stage end.
template <int D>
class HealthMonitor {
 public:
  explicit HealthMonitor(const Simulation<D>& sim, HealthLimits limits = {})
      : m_limits(std::move(limits)),
        m_ref(make_health_reference(sim, m_limits)),
        m_last(sim.step_count()) {}

  /// Checks when `interval` steps have passed since the last check, and at once when the
  /// last force evaluation's largest overlap (ContactStats, free to read) is above the
  /// limit, so that a short collision between two checks is not missed.
  std::optional<HealthDiagnosis> after_step(const Simulation<D>& sim) {
    const bool deep = m_limits.max_overlap_ratio > 0.0 &&
                      sim.stats().max_overlap_ratio > m_limits.max_overlap_ratio;
    if (!deep && (m_limits.interval <= 0 || sim.step_count() - m_last < m_limits.interval))
      return {};
    return check(sim);
  }
  /// Checks now.
  std::optional<HealthDiagnosis> check(const Simulation<D>& sim) {
    m_last = sim.step_count();
    ++m_checks;
    return check_health(sim, m_limits, m_ref);
  }
  const HealthLimits& limits() const { return m_limits; }
  const HealthReference<D>& reference() const { return m_ref; }
  long checks() const { return m_checks; }  ///< checks run so far
  /// The reference and schedule (checkpoints; the limits come from the scenario).
  template <class Archive>
  void persist(Archive& ar) {
    ar(m_ref, m_last, m_checks);
  }

 private:
  HealthLimits m_limits;
  HealthReference<D> m_ref;
  long m_last = 0;
  long m_checks = 0;
};

}  // namespace tdem
