#pragma once
// probes.csv and the log-law analysis of the probe series (docs/MODEL.md §6). A probe's members
// are chosen afresh at the start of every stage (fill moves the particles); its
// temperature is the heat-capacity-weighted mean over them, counting heat that has been
// generated but not yet applied.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tdem/io/run_summary.hpp"
#include "tdem/sim/probe.hpp"
#include "tdem/state/particle_store.hpp"

namespace tdem::io {

/// What a [[probe]] asks for.
struct ProbeSpec {
  std::string name;
  bool box = false;
  std::array<double, 3> point{};               ///< [m]
  std::array<double, 3> box_min{}, box_max{};  ///< [m]
};

/// T_i + heat_pending_i / (m c)_i: the temperature each particle will have once the heat
/// generated since the last thermal update is applied (fixed-temperature particles: T_i) [K].
template <int D>
void effective_temperatures(const ParticleStore<D>& p, std::vector<double>& out);

class ProbeRecorder {
 public:
  ProbeRecorder(std::vector<ProbeSpec> specs, int dimension);

  std::size_t size() const { return m_specs.size(); }
  long rows() const { return static_cast<long>(m_time.size()); }

  /// Chooses every probe's members for a new stage. Returns a warning per box probe that
  /// holds no particle centre (it reads NaN in this stage).
  template <int D>
  std::vector<std::string> begin_stage(const std::string& stage, const ParticleStore<D>& p);

  /// One row: simulated time [s] and time since the stage began [s].
  template <int D>
  void sample(double time, double stage_time, const ParticleStore<D>& p);

  /// Stage and time of the last row (stage -1: none yet).
  int last_stage() const { return m_stage_of.empty() ? -1 : m_stage_of.back(); }
  double last_time() const { return m_time.empty() ? 0.0 : m_time.back(); }
  int stages() const { return static_cast<int>(m_stage_names.size()); }

  /// probes.csv: stage, time [s], then one temperature column [K] per probe.
  std::string csv() const;

  /// Fits dT = A ln t + B to each probe. stage >= 0: the rows of that stage, t = time since
  /// it began, dT = rise since its first row; stage < 0: every row, t = time since the run
  /// began, dT = rise since the first row. The window [t0, t1] is in that t [s]; t = 0 and
  /// NaN rows are left out. A probe whose final change is under a tenth of its largest
  /// excursion (heat passed through it and left) has t_half NaN.
  std::vector<ProbeSummary> analyse(int stage, double t0, double t1) const;
  /// The same with each probe's own window: its rising part, from the last sample at which
  /// its change is at most fractions[0] of the final change to the first at which it has
  /// reached fractions[1] of it (both within the series). No such part: A, B, R^2 NaN.
  std::vector<ProbeSummary> analyse_rise(int stage, std::array<double, 2> fractions) const;

  /// The recorded series and the members of every stage so far (checkpoints).
  template <class Archive>
  void persist(Archive& ar) {
    ar(m_stage_names, m_members, m_stage_of, m_time, m_stage_time, m_values);
  }

 private:
  std::vector<ProbeSpec> m_specs;
  int m_dim;
  std::vector<std::string> m_stage_names;
  std::vector<std::vector<std::optional<Probe>>> m_members;  // per stage, per probe
  std::vector<int> m_stage_of;                               // per row
  std::vector<double> m_time, m_stage_time;                  // per row [s]
  std::vector<std::vector<double>> m_values;                 // per probe, per row [K]
  std::vector<double> m_scratch;                             // effective temperatures [K]

  /// analyse() with either a fixed window or (rise) each probe's rising part.
  std::vector<ProbeSummary> analyse_impl(int stage, double t0, double t1,
                                         const std::array<double, 2>* rise) const;
};

}  // namespace tdem::io
