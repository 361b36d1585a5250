// The engine's spatial order (src/tdem/neighbor/spatial_order.hpp) and ParticleStore::permute:
// a permutation, sorted by cell (x fastest), stable, and the particles travel whole.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "tdem/neighbor/spatial_order.hpp"
#include "tdem/state/particle_store.hpp"

namespace {

using namespace tdem;

TEST(SpatialOrder, IsAPermutationSortedByCellXFastest) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.01, 0.03);
  std::vector<Vec3> x(5000);
  for (auto& p : x) p = Vec3{{u(rng), u(rng), u(rng)}};
  const double cell = 2e-3;
  const std::vector<std::uint32_t> order = spatial_order<3>(x, cell);
  ASSERT_EQ(order.size(), x.size());
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], k);
  // cell coordinates (z, y, x) from the lowest corner never decrease along the order; in
  // one cell, input order
  Vec3 lo{{1.0, 1.0, 1.0}};
  for (const auto& p : x)
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], p[d]);
  auto cell_of = [&](std::uint32_t i) {
    std::array<long, 3> c{};
    for (int d = 0; d < 3; ++d) c[2 - d] = static_cast<long>(std::floor((x[i][d] - lo[d]) / cell));
    return c;
  };
  for (std::size_t k = 1; k < order.size(); ++k) {
    const auto a = cell_of(order[k - 1]), b = cell_of(order[k]);
    ASSERT_LE(a, b) << k;
    if (a == b) {
      ASSERT_LT(order[k - 1], order[k]) << "stable in a cell";
    }
  }
}

TEST(SpatialOrder, SortedInputStaysAndDegenerateCasesAreIdentity) {
  std::vector<Vec2> line;
  for (int i = 0; i < 100; ++i) line.push_back(Vec2{{1e-3 * i, 0.0}});
  std::vector<std::uint32_t> identity(line.size());
  std::iota(identity.begin(), identity.end(), 0u);
  EXPECT_EQ(spatial_order<2>(line, 1e-3), identity);
  EXPECT_EQ(spatial_order<2>(line, 0.0), identity);  // no grid: keep the order
  EXPECT_TRUE(spatial_order<2>({}, 1e-3).empty());
}

TEST(SpatialOrder, PermuteMovesEveryFieldAndKeepsIds) {
  ParticleStore<2> p;
  for (int i = 0; i < 4; ++i) {
    const std::size_t k = p.add(Vec2{{1.0 * i, 0.0}}, 0.1 * (i + 1), i % 2, 300.0 + i);
    p.v[k] = Vec2{{2.0 * i, 0.0}};
    p.flags[k] = static_cast<std::uint8_t>(i == 2 ? kFixedMotion : 0);
  }
  p.permute({2, 0, 3, 1});
  const int expect[4] = {2, 0, 3, 1};
  for (int k = 0; k < 4; ++k) {
    const int i = expect[k];
    EXPECT_EQ(p.id[k], i);
    EXPECT_EQ(p.x[k][0], 1.0 * i);
    EXPECT_EQ(p.v[k][0], 2.0 * i);
    EXPECT_DOUBLE_EQ(p.radius[k], 0.1 * (i + 1));
    EXPECT_DOUBLE_EQ(p.radius0[k], 0.1 * (i + 1));
    EXPECT_EQ(p.material[k], i % 2);
    EXPECT_EQ(p.temperature[k], 300.0 + i);
    EXPECT_EQ(p.fixed_motion(k), i == 2);
  }
}

}  // namespace
