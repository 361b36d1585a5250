#pragma once
// What a contact remembers from one step to the next: the tangential spring, and the
// forces and spring energy of the previous step, so that dissipation is booked with the
// trapezoidal rule over each step (consistent with velocity Verlet to second order).
//
// Compact layout (8 doubles in 3D, one cache line): the previous step's spring force and
// spring energy are not stored but follow from the spring and the tangential stiffness of
// that step, f_s = -s_t xi and E_s = s_t |xi|^2 / 2 (the same arithmetic that produced them).
#include <array>
#include <cstddef>
#include <vector>

#include "tdem/core/vec.hpp"

namespace tdem {

template <int D>
struct ContactHistory {
  Vec<D> xi{};                  ///< tangential spring displacement [m]
  double stiffness = 0.0;       ///< tangential stiffness s_t of the previous step [N/m]
  Vec<D> tangential_damping{};  ///< tangential dashpot force on i, previous step [N]
  double normal_damping = 0.0;  ///< normal dashpot force (repulsive > 0), previous step [N]

  /// Tangential spring force on i of the previous step [N].
  Vec<D> spring_force() const { return -stiffness * xi; }
  /// Tangential spring energy of the previous step [J].
  double spring_energy() const { return 0.5 * stiffness * norm2(xi); }

  bool active() const { return normal_damping != 0.0 || xi != Vec<D>{}; }
};

/// The histories of a neighbour list's pairs as columns, one array per component and pair
/// slot k, so that the pair kernel loads and stores them as vectors over consecutive slots
/// (src/tdem/sim/simulation_pairs.cpp). Same fields as ContactHistory.
template <int D>
struct ContactHistoryColumns {
  std::array<std::vector<double>, D> xi;                  ///< [m]
  std::vector<double> stiffness;                          ///< [N/m]
  std::array<std::vector<double>, D> tangential_damping;  ///< [N]
  std::vector<double> normal_damping;                     ///< [N]

  std::size_t size() const { return stiffness.size(); }
  /// n slots, every one without history.
  void assign_empty(std::size_t n) {
    for (int a = 0; a < D; ++a) {
      xi[a].assign(n, 0.0);
      tangential_damping[a].assign(n, 0.0);
    }
    stiffness.assign(n, 0.0);
    normal_damping.assign(n, 0.0);
  }
  ContactHistory<D> get(std::size_t k) const {
    ContactHistory<D> h;
    for (int a = 0; a < D; ++a) {
      h.xi[a] = xi[a][k];
      h.tangential_damping[a] = tangential_damping[a][k];
    }
    h.stiffness = stiffness[k];
    h.normal_damping = normal_damping[k];
    return h;
  }
  void set(std::size_t k, const ContactHistory<D>& h) {
    for (int a = 0; a < D; ++a) {
      xi[a][k] = h.xi[a];
      tangential_damping[a][k] = h.tangential_damping[a];
    }
    stiffness[k] = h.stiffness;
    normal_damping[k] = h.normal_damping;
  }
  bool active(std::size_t k) const { return get(k).active(); }
  /// Slot `to` of this takes slot `from` of `other`.
  void copy_slot(std::size_t to, const ContactHistoryColumns& other, std::size_t from) {
    for (int a = 0; a < D; ++a) {
      xi[a][to] = other.xi[a][from];
      tangential_damping[a][to] = other.tangential_damping[a][from];
    }
    stiffness[to] = other.stiffness[from];
    normal_damping[to] = other.normal_damping[from];
  }

  template <class Archive>
  void persist(Archive& ar) {
    ar(xi, stiffness, tangential_damping, normal_damping);
  }
};

}  // namespace tdem
