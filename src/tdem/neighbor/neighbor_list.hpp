#pragma once
// Cell grid + CSR Verlet half list with a skin. Each pair (i, j), i < j, whose surfaces are
// closer than the skin is listed once in row i. Per-pair contact history lives beside the
// list and is carried to the new list at every rebuild by partner index.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "tdem/contact/contact_history.hpp"
#include "tdem/core/vec.hpp"

namespace tdem {

template <int D>
class NeighborList {
 public:
  /// skin [m]: extra gap kept in the list; the list stays valid while no particle has moved
  /// (plus grown) by more than skin / 2 since the last build.
  explicit NeighborList(double skin = 0.0) : m_skin(skin) {}

  void set_skin(double skin) { m_skin = skin; }
  double skin() const { return m_skin; }

  /// Rebuilds the list from positions x [m] and radii r [m], carrying history over.
  void build(const std::vector<Vec<D>>& x, const std::vector<double>& r);

  /// True when the list may have missed a contact (displacement + growth > skin/2).
  bool needs_rebuild(const std::vector<Vec<D>>& x, const std::vector<double>& r) const;

  /// True when particle i, now at x [m] with radius r [m], may have left the list's reach
  /// (needs_rebuild for one particle; list built for at least i + 1 particles).
  bool moved_too_far(std::size_t i, const Vec<D>& x, double r) const {
    const double moved = norm(x - m_x_build[i]) + std::max(0.0, r - m_r_build[i]);
    return !(moved <= 0.5 * m_skin);  // also catches NaN
  }
  /// Particles of the last build.
  std::size_t built_for() const { return m_x_build.size(); }

  std::size_t rows() const { return m_offsets.empty() ? 0 : m_offsets.size() - 1; }
  std::size_t pairs() const { return m_partners.size(); }
  const std::vector<std::uint32_t>& offsets() const { return m_offsets; }
  const std::vector<std::uint32_t>& partners() const { return m_partners; }
  long builds() const { return m_builds; }

  /// Contact history per listed pair, as columns over the pair slots; cleared for pairs not
  /// in contact.
  ContactHistoryColumns<D>& history() { return m_history; }
  /// The law columns the history keeps (the largest kHistory of the run's laws), from the
  /// next build on (a build before the first keeps none).
  void set_law_columns(int n) {
    m_history.set_law_columns(n);
    m_new_history.set_law_columns(n);
  }
  const ContactHistoryColumns<D>& history() const { return m_history; }

  /// Visits every member that persists from step to step (checkpoints,
  /// src/tdem/io/checkpoint.*): a member added here must be added to this list.
  template <class Archive>
  void persist(Archive& ar) {
    ar(m_skin, m_builds, m_offsets, m_partners, m_history, m_x_build, m_r_build);
  }

 private:
  double m_skin;
  long m_builds = 0;
  std::vector<std::uint32_t> m_offsets;   // CSR row starts, size N + 1
  std::vector<std::uint32_t> m_partners;  // partner index j > i
  ContactHistoryColumns<D> m_history;     // per slot
  std::vector<Vec<D>> m_x_build;          // positions at the last build
  std::vector<double> m_r_build;          // radii at the last build
  // scratch reused between builds (no allocation in steady state)
  std::vector<std::uint32_t> m_cell_start, m_cell_items, m_new_offsets, m_new_partners;
  ContactHistoryColumns<D> m_new_history;
};

}  // namespace tdem
