#pragma once
// What a contact remembers from one step to the next: the tangential spring, and the
// forces and spring energy of the previous step, so that dissipation is booked with the
// trapezoidal rule over each step (consistent with velocity Verlet to second order), and
// the history its contact law declares (contact_law.hpp: kHistory doubles).
//
// The previous step's spring force and spring energy are not stored but follow from the
// spring and the tangential stiffness of that step, f_s = -s_t xi and E_s = s_t |xi|^2 / 2,
// and that stiffness follows from the contact radius of that step, which is stored: s_t =
// Law::tangential_stiffness(a) (the same arithmetic that produced it). The contact radius
// also gives the readers of the frozen network their conductance, H = 2 k_ij a.
#include <algorithm>
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "tdem/contact/law_limits.hpp"
#include "tdem/core/aligned_allocator.hpp"
#include "tdem/core/vec.hpp"

namespace tdem {

template <int D>
struct ContactHistory {
  Vec<D> xi{};                   ///< tangential spring displacement [m]
  double contact_radius = 0.0;   ///< the law's contact radius a of the previous step [m]
  Vec<D> tangential_damping{};   ///< tangential dashpot force on i, previous step [N]
  double normal_damping = 0.0;   ///< normal dashpot force (repulsive > 0), previous step [N]
  double law[kLawHistory] = {};  ///< the contact law's own history (its kHistory first)

  bool active() const {
    bool any = normal_damping != 0.0 || xi != Vec<D>{};
    for (double v : law) any = any || v != 0.0;
    return any;
  }
};

/// The histories of a neighbour list's pairs as columns, one per component, over the pair
/// slots k, so that the pair kernel loads and stores them as vectors over consecutive slots
/// (src/tdem/sim/pair_chunk.hpp). Same fields as ContactHistory; the contact-radius column
/// is also what the thermal limit, the sub-steps and the relaxation's graph read (H = 2 k a,
/// Simulation::slot_conductance). The kernel of a law touches only the law columns the law
/// declares.
///
/// The columns share one buffer, aligned on a cache line, and are staggered: column c starts
/// c cache lines past a multiple of 4 KiB from the first, so that the kernel's 2D + 2 streams fall
/// into different L1 sets and their loads and stores are not 4 KiB apart (aliased), which cost ~10
/// % of the law.
template <int D>
class ContactHistoryColumns {
 public:
  // xi, contact radius, damping, normal (the law's columns follow: law_columns())
  static constexpr int kSpringColumns = 2 * D + 2;

  std::size_t size() const { return m_size; }
  /// How many law columns the buffer has (the largest kHistory of the run's laws; the
  /// others read as 0): a law of no history of its own costs no column to copy at rebuilds
  /// (with two unused columns, the reference benchmark's step on two threads took 25 %
  /// longer). Set before assign_empty; kept by it.
  int law_columns() const { return m_law_columns; }
  void set_law_columns(int n) { m_law_columns = n; }
  /// n slots, every one without history.
  void assign_empty(std::size_t n) {
    m_size = n;
    // a stride of 4 KiB-multiples plus one cache line (8 doubles)
    m_stride = n == 0 ? 0 : (n + 511) / 512 * 512 + 8;
    m_data.assign(m_stride * columns(), 0.0);
  }

  double* xi(int a) { return column(a); }  ///< [m]
  const double* xi(int a) const { return column(a); }
  double* contact_radius() { return column(D); }  ///< [m]
  const double* contact_radius() const { return column(D); }
  double* tangential_damping(int a) { return column(D + 1 + a); }  ///< [N]
  const double* tangential_damping(int a) const { return column(D + 1 + a); }
  double* normal_damping() { return column(2 * D + 1); }  ///< [N]
  const double* normal_damping() const { return column(2 * D + 1); }
  /// The law's column c (c < law_columns(); nullptr beyond).
  double* law(int c) { return c < m_law_columns ? column(kSpringColumns + c) : nullptr; }
  const double* law(int c) const {
    return c < m_law_columns ? column(kSpringColumns + c) : nullptr;
  }

  ContactHistory<D> get(std::size_t k) const {
    ContactHistory<D> h;
    for (int a = 0; a < D; ++a) {
      h.xi[a] = xi(a)[k];
      h.tangential_damping[a] = tangential_damping(a)[k];
    }
    h.contact_radius = contact_radius()[k];
    h.normal_damping = normal_damping()[k];
    for (int c = 0; c < m_law_columns; ++c) h.law[c] = law(c)[k];
    return h;
  }
  void set(std::size_t k, const ContactHistory<D>& h) {
    for (int a = 0; a < D; ++a) {
      xi(a)[k] = h.xi[a];
      tangential_damping(a)[k] = h.tangential_damping[a];
    }
    contact_radius()[k] = h.contact_radius;
    normal_damping()[k] = h.normal_damping;
    for (int c = 0; c < m_law_columns; ++c) law(c)[k] = h.law[c];
  }
  bool active(std::size_t k) const { return get(k).active(); }
  /// Slot `to` of this takes slot `from` of `other`.
  void copy_slot(std::size_t to, const ContactHistoryColumns& other, std::size_t from) {
    const int n = std::min(columns(), other.columns());  // (other's extra law columns: none)
    for (int c = 0; c < n; ++c) column(c)[to] = other.column(c)[from];
  }

  template <class Archive>
  void persist(Archive& ar) {
    ar(m_size, m_stride, m_law_columns, m_data);
  }

 private:
  int columns() const { return kSpringColumns + m_law_columns; }
  double* column(int c) { return m_data.data() + c * m_stride; }
  const double* column(int c) const { return m_data.data() + c * m_stride; }

  std::size_t m_size = 0;
  std::size_t m_stride = 0;                              // doubles from one column to the next
  int m_law_columns = 0;                                 // (<= kLawHistory)
  std::vector<double, AlignedAllocator<double>> m_data;  // columns() columns of m_stride doubles
};

}  // namespace tdem
