#include "tdem/neighbor/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace tdem {

template <int D>
bool NeighborList<D>::needs_rebuild(const std::vector<Vec<D>>& x,
                                    const std::vector<double>& r) const {
  if (m_x_build.size() != x.size()) return true;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (moved_too_far(i, x[i], r[i])) return true;
  return false;
}

template <int D>
void NeighborList<D>::build(const std::vector<Vec<D>>& x, const std::vector<double>& r) {
  const std::size_t n = x.size();
  ++m_builds;
  m_new_offsets.assign(n + 1, 0);
  m_new_partners.clear();
  if (n == 0) {
    m_offsets = m_new_offsets;
    m_partners.clear();
    m_history.assign_empty(0);
    m_x_build.clear();
    m_r_build.clear();
    return;
  }

  // Grid over the bounding box, cell edge >= largest possible cut-off 2 R_max + skin.
  Vec<D> lo, hi;
  for (int d = 0; d < D; ++d) {
    lo[d] = std::numeric_limits<double>::max();
    hi[d] = std::numeric_limits<double>::lowest();
  }
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) {
      lo[d] = std::min(lo[d], x[i][d]);
      hi[d] = std::max(hi[d], x[i][d]);
    }
    r_max = std::max(r_max, r[i]);
  }
  double cell = 2.0 * r_max + m_skin;
  // keep the grid at most ~2 cells per particle (a stray particle must not blow it up)
  auto count_cells = [&](double c) {
    double total = 1.0;
    for (int d = 0; d < D; ++d) total *= std::floor((hi[d] - lo[d]) / c) + 1.0;
    return total;
  };
  while (count_cells(cell) > 2.0 * static_cast<double>(n) + 64.0) cell *= 1.5;
  std::array<long, D> dims{};
  long total_cells = 1;
  for (int d = 0; d < D; ++d) {
    dims[d] = static_cast<long>(std::floor((hi[d] - lo[d]) / cell)) + 1;
    total_cells *= dims[d];
  }
  auto cell_coord = [&](const Vec<D>& p, int d) {
    long c = static_cast<long>((p[d] - lo[d]) / cell);
    return std::clamp(c, 0L, dims[d] - 1);
  };
  auto cell_index = [&](const std::array<long, D>& c) {
    long idx = 0;
    for (int d = D - 1; d >= 0; --d) idx = idx * dims[d] + c[d];
    return idx;
  };

  // Counting sort of particles into cells.
  m_cell_start.assign(total_cells + 1, 0);
  std::vector<long> cell_of(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::array<long, D> c;
    for (int d = 0; d < D; ++d) c[d] = cell_coord(x[i], d);
    cell_of[i] = cell_index(c);
    ++m_cell_start[cell_of[i] + 1];
  }
  for (long c = 0; c < total_cells; ++c) m_cell_start[c + 1] += m_cell_start[c];
  m_cell_items.resize(n);
  {
    std::vector<std::uint32_t> fill(m_cell_start.begin(), m_cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      m_cell_items[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }

  // Rows: for each i, partners j > i in the 3^D surrounding cells, sorted by j.
  std::vector<std::uint32_t> row;
  for (std::size_t i = 0; i < n; ++i) {
    row.clear();
    std::array<long, D> c;
    for (int d = 0; d < D; ++d) c[d] = cell_coord(x[i], d);
    std::array<long, D> o{};
    for (int d = 0; d < D; ++d) o[d] = -1;
    while (true) {
      std::array<long, D> nc;
      bool inside = true;
      for (int d = 0; d < D; ++d) {
        nc[d] = c[d] + o[d];
        inside = inside && nc[d] >= 0 && nc[d] < dims[d];
      }
      if (inside) {
        const long idx = cell_index(nc);
        for (std::uint32_t k = m_cell_start[idx]; k < m_cell_start[idx + 1]; ++k) {
          const std::uint32_t j = m_cell_items[k];
          if (j <= i) continue;
          const double cut = r[i] + r[j] + m_skin;
          if (norm2(x[j] - x[i]) < cut * cut) row.push_back(j);
        }
      }
      int d = 0;
      while (d < D && ++o[d] > 1) o[d++] = -1;
      if (d == D) break;
    }
    std::sort(row.begin(), row.end());
    m_new_partners.insert(m_new_partners.end(), row.begin(), row.end());
    m_new_offsets[i + 1] = static_cast<std::uint32_t>(m_new_partners.size());
  }

  // Carry the history over: rows of old and new list are both sorted by partner.
  m_new_history.assign_empty(m_new_partners.size());
  if (m_offsets.size() == n + 1) {
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t a = m_offsets[i], a_end = m_offsets[i + 1];
      for (std::uint32_t b = m_new_offsets[i]; b < m_new_offsets[i + 1]; ++b) {
        while (a < a_end && m_partners[a] < m_new_partners[b]) ++a;
        if (a < a_end && m_partners[a] == m_new_partners[b]) {
          m_new_history.copy_slot(b, m_history, a);
        }
      }
    }
  }
  m_offsets.swap(m_new_offsets);
  m_partners.swap(m_new_partners);
  std::swap(m_history, m_new_history);
  m_x_build = x;
  m_r_build = r;
}

template class NeighborList<2>;
template class NeighborList<3>;

}  // namespace tdem
