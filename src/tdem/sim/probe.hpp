#pragma once
// Probes (docs/MODEL.md §6): a point or a box in the bed whose temperature is the
// heat-capacity-weighted mean of its particles, and the time grids they are sampled on
// (logarithmic in the relaxation stage, linear in the impact stage).
#include <cstdint>
#include <string>
#include <vector>

#include "tdem/core/vec.hpp"
#include "tdem/state/particle_store.hpp"

namespace tdem {

class Probe {
 public:
  /// The particles whose disk/sphere contains `point` [m]; the nearest particle (centre
  /// distance minus radius) when none does. Throws InputError on an empty store.
  template <int D>
  static Probe at_point(std::string name, const ParticleStore<D>& particles, const Vec<D>& point);
  /// The particles whose centres lie in the box [lo, hi] [m]. Throws InputError when the box
  /// holds no centre.
  template <int D>
  static Probe in_box(std::string name, const ParticleStore<D>& particles, const Vec<D>& lo,
                      const Vec<D>& hi);
  /// Given particles, with their heat capacities m c [J/K] (indexed like the store).
  static Probe of_particles(std::string name, std::vector<std::uint32_t> members,
                            const std::vector<double>& heat_capacity);

  const std::string& name() const { return m_name; }
  const std::vector<std::uint32_t>& members() const { return m_members; }
  /// Total heat capacity of the members [J/K].
  double heat_capacity() const { return m_total; }
  /// sum_i C_i T_i / sum_i C_i over the members, from per-particle T [K].
  double temperature(const std::vector<double>& temperature) const;

  template <class Archive>
  void persist(Archive& ar) {
    ar(m_name, m_members, m_weight, m_total);
  }

 private:
  std::string m_name;
  std::vector<std::uint32_t> m_members;
  std::vector<double> m_weight;  // C_i / sum C [-]
  double m_total = 0.0;
};

/// Probes with their sampled time series.
class ProbeSet {
 public:
  void add(Probe probe);
  std::size_t size() const { return m_probes.size(); }
  const Probe& probe(std::size_t k) const { return m_probes[k]; }
  /// Records every probe's temperature at time t [s].
  void sample(double t, const std::vector<double>& temperature);
  const std::vector<double>& times() const { return m_times; }                    ///< [s]
  const std::vector<double>& series(std::size_t k) const { return m_series[k]; }  ///< [K]
  /// series(k) minus its first sample: the rise since sampling began [K].
  std::vector<double> rise(std::size_t k) const;

 private:
  std::vector<Probe> m_probes;
  std::vector<double> m_times;
  std::vector<std::vector<double>> m_series;
};

/// t_first, t_first 10^(1/n), t_first 10^(2/n), ... up to t_last, which always ends the
/// grid (n = points_per_decade > 0, 0 < t_first <= t_last) [s].
std::vector<double> log_time_grid(double t_first, double t_last, double points_per_decade);
/// t_first, t_first + interval, ... up to t_last, which always ends the grid [s].
std::vector<double> linear_time_grid(double t_first, double t_last, double interval);

}  // namespace tdem
