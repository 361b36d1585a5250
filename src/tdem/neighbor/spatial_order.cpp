#include "tdem/neighbor/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace tdem {

template <int D>
std::vector<std::uint32_t> spatial_order(const std::vector<Vec<D>>& x, double cell) {
  const std::size_t n = x.size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  if (n < 2 || !(cell > 0.0)) return order;
  Vec<D> lo;
  for (int d = 0; d < D; ++d) lo[d] = std::numeric_limits<double>::max();
  for (const Vec<D>& p : x)
    for (int d = 0; d < D; ++d) lo[d] = std::min(lo[d], p[d]);
  // cell coordinates, 21 bits per axis (a grid of 2 million cells per axis at most; cells
  // beyond merge into the last, which only coarsens the order)
  constexpr double kMaxCell = (1 << 21) - 1;
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t k = 0;
    for (int d = D - 1; d >= 0; --d) {
      const double c = std::clamp(std::floor((x[i][d] - lo[d]) / cell), 0.0, kMaxCell);
      k = (k << 21) | static_cast<std::uint64_t>(c);  // (NaN clamps to 0)
    }
    key[i] = k;
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  return order;
}

template std::vector<std::uint32_t> spatial_order<2>(const std::vector<Vec<2>>&, double);
template std::vector<std::uint32_t> spatial_order<3>(const std::vector<Vec<3>>&, double);

}  // namespace tdem
