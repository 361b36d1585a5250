// The neighbour list against a brute-force O(N^2) search, on random polydisperse packings
// (radius ratio 4), before and after many rebuilds, and the history carried across them.
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "tdem/core/rng.hpp"
#include "tdem/neighbor/neighbor_list.hpp"

namespace {

using Pair = std::pair<std::uint32_t, std::uint32_t>;

template <int D>
std::set<Pair> brute_force(const std::vector<tdem::Vec<D>>& x, const std::vector<double>& r,
                           double skin) {
  std::set<Pair> out;
  for (std::uint32_t i = 0; i < x.size(); ++i)
    for (std::uint32_t j = i + 1; j < x.size(); ++j) {
      const double cut = r[i] + r[j] + skin;
      if (tdem::norm2(x[j] - x[i]) < cut * cut) out.insert({i, j});
    }
  return out;
}

template <int D>
std::set<Pair> listed(const tdem::NeighborList<D>& list) {
  std::set<Pair> out;
  for (std::uint32_t i = 0; i + 1 < list.offsets().size(); ++i)
    for (std::uint32_t k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k)
      out.insert({i, list.partners()[k]});
  return out;
}

template <int D>
void check_random_packing(unsigned seed) {
  tdem::Rng rng(seed);
  const int n = D == 3 ? 1500 : 1200;
  const double r_min = 0.25e-3, r_max = 1e-3, side = D == 3 ? 0.02 : 0.05;
  std::vector<tdem::Vec<D>> x(n);
  std::vector<double> r(n);
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) x[i][d] = rng.uniform(0.0, side);
    r[i] = rng.uniform(r_min, r_max);
  }
  const double skin = 0.2e-3;
  tdem::NeighborList<D> list(skin);
  list.build(x, r);
  ASSERT_EQ(listed(list), brute_force(x, r, skin));

  // mark the history of each listed pair with its own ids
  auto mark = [&] {
    for (std::uint32_t i = 0; i + 1 < list.offsets().size(); ++i)
      for (std::uint32_t k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
        tdem::ContactHistory<D> h;
        h.xi[0] = i;
        h.xi[1] = list.partners()[k];
        h.normal_damping = 1.0 + k;  // every column is carried
        list.history().set(k, h);
      }
  };
  mark();
  int rebuilds = 0;
  for (int move = 0; move < 200; ++move) {
    for (int i = 0; i < n; ++i)
      for (int d = 0; d < D; ++d) x[i][d] += rng.uniform(-0.1, 0.1) * skin;
    if (list.needs_rebuild(x, r)) {
      const auto before = listed(list);
      list.build(x, r);
      ++rebuilds;
      ASSERT_EQ(listed(list), brute_force(x, r, skin)) << "after rebuild " << rebuilds;
      // pairs listed before and after keep their history, new pairs start empty
      for (std::uint32_t i = 0; i + 1 < list.offsets().size(); ++i)
        for (std::uint32_t k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
          const auto j = list.partners()[k];
          if (before.count({i, j})) {
            ASSERT_EQ(list.history().get(k).xi[0], i);
            ASSERT_EQ(list.history().get(k).xi[1], j);
            ASSERT_GT(list.history().get(k).normal_damping, 0.0);
          } else {
            ASSERT_FALSE(list.history().active(k));
          }
        }
      mark();
    } else {
      // between rebuilds every touching pair must be listed
      const auto touching = brute_force(x, r, 0.0);
      const auto have = listed(list);
      for (const auto& p : touching) ASSERT_TRUE(have.count(p)) << p.first << "-" << p.second;
    }
  }
  EXPECT_GE(rebuilds, 20);
}

TEST(NeighborList, MatchesBruteForce3D) {
  check_random_packing<3>(1);
}
TEST(NeighborList, MatchesBruteForce2D) {
  check_random_packing<2>(2);
}

TEST(NeighborList, StrayParticleDoesNotBlowUpGrid) {
  std::vector<tdem::Vec3> x = {{{0, 0, 0}}, {{0.0015, 0, 0}}, {{1e3, 1e3, 1e3}}};
  std::vector<double> r = {1e-3, 1e-3, 1e-3};
  tdem::NeighborList<3> list(1e-4);
  list.build(x, r);
  EXPECT_EQ(listed(list), brute_force(x, r, 1e-4));
}

}  // namespace
