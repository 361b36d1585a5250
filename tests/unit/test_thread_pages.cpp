// Per-thread buffers on pages of their own (tdem/sim/thread_pages.hpp): every PerThread
// element and every PageVector's storage starts on a page boundary, and no byte of one
// thread's buffer shares a 4 KB page with another's, whatever the element size.
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

#include "tdem/sim/pair_chunk.hpp"
#include "tdem/sim/thread_pages.hpp"

namespace {

using tdem::kPageBytes;

std::uintptr_t address(const void* p) {
  return reinterpret_cast<std::uintptr_t>(p);
}

/// The first and one past the last page that [p, p + bytes) touches.
std::pair<std::uintptr_t, std::uintptr_t> pages(const void* p, std::size_t bytes) {
  return {address(p) / kPageBytes, (address(p) + bytes - 1) / kPageBytes + 1};
}

template <class T>
void expect_own_pages(tdem::PerThread<T>& buffers) {
  for (std::size_t t = 0; t < buffers.size(); ++t) {
    EXPECT_EQ(address(&buffers[t]) % kPageBytes, 0u) << "buffer " << t;
    if (t == 0) continue;
    const auto previous = pages(&buffers[t - 1], sizeof(T));
    const auto current = pages(&buffers[t], sizeof(T));
    EXPECT_LE(previous.second, current.first) << "buffers " << t - 1 << " and " << t;
  }
}

TEST(ThreadPages, PerThreadBuffersStartOnPagesOfTheirOwn) {
  tdem::PerThread<double> small;  // one double: one page each
  small.assign(3, 1.5);
  ASSERT_EQ(small.size(), 3u);
  expect_own_pages(small);
  EXPECT_EQ(small[2], 1.5);

  tdem::PerThread<tdem::PairBlock<3>> blocks;  // the pair kernel's buffer: several pages
  blocks.resize(4);
  static_assert(sizeof(tdem::PairBlock<3>) > kPageBytes);
  expect_own_pages(blocks);
  blocks[1].d[0][0] = 2.0;  // the buffers are usable and distinct
  blocks[2].d[0][0] = 3.0;
  EXPECT_EQ(blocks[1].d[0][0], 2.0);
  EXPECT_EQ(blocks[2].d[0][0], 3.0);
}

TEST(ThreadPages, PageVectorsShareNoPageWithOtherAllocations) {
  // small vectors, which a general allocator would place side by side
  std::vector<tdem::PageVector<double>> parts(5);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    parts[k].assign(3 + k, static_cast<double>(k));
    EXPECT_EQ(address(parts[k].data()) % kPageBytes, 0u) << "vector " << k;
  }
  for (std::size_t a = 0; a < parts.size(); ++a)
    for (std::size_t b = a + 1; b < parts.size(); ++b) {
      const auto pa = pages(parts[a].data(), parts[a].size() * sizeof(double));
      const auto pb = pages(parts[b].data(), parts[b].size() * sizeof(double));
      EXPECT_TRUE(pa.second <= pb.first || pb.second <= pa.first) << a << " and " << b;
    }
  // growing past a page keeps the values (the allocator rounds up to whole pages)
  tdem::PageVector<double> grown(10);
  std::iota(grown.begin(), grown.end(), 0.0);
  grown.resize(3 * kPageBytes / sizeof(double));
  EXPECT_EQ(address(grown.data()) % kPageBytes, 0u);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(grown[i], i);
}

}  // namespace
