// PartQueues (which thread runs which part of the pair kernel): every part is taken exactly
// once, a thread takes its own parts first and in order, a thread done with its own takes
// the last parts left of another queue, and the queues remember who took which part (the
// particle passes follow it).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "tdem/sim/part_queues.hpp"

namespace {

using tdem::PartQueues;

TEST(PartQueues, OwnPartsFirstInOrderThenTheOthersFromTheBack) {
  PartQueues q;
  q.reset(2, 4);  // thread 0: parts 0-3, thread 1: parts 4-7
  EXPECT_EQ(q.take(0), 0);
  EXPECT_EQ(q.take(0), 1);
  EXPECT_EQ(q.take(1), 4);
  // thread 1 runs out of its own (5, 6, 7), then takes thread 0's last ones (3, then 2)
  EXPECT_EQ(q.take(1), 5);
  EXPECT_EQ(q.take(1), 6);
  EXPECT_EQ(q.take(1), 7);
  EXPECT_EQ(q.take(1), 3);
  EXPECT_EQ(q.take(0), 2);
  EXPECT_EQ(q.take(0), -1);
  EXPECT_EQ(q.take(1), -1);
  // a reset hands out every part again
  q.reset(2, 4);
  EXPECT_EQ(q.take(1), 4);
  EXPECT_EQ(q.take(0), 0);
}

TEST(PartQueues, FewerTakersThanQueuesStillTakeEveryPart) {
  PartQueues q;
  q.reset(3, 2);  // a team smaller than asked for: thread 0 alone
  std::vector<int> taken;
  for (int p; (p = q.take(0)) >= 0;) taken.push_back(p);
  EXPECT_EQ(taken, (std::vector<int>{0, 1, 3, 2, 5, 4}));
}

TEST(PartQueues, ConcurrentTakersTakeEachPartExactlyOnce) {
  constexpr int kThreads = 4, kParts = 256, kRepeats = 300;
  PartQueues q;
  for (int r = 0; r < kRepeats; ++r) {
    q.reset(kThreads, kParts);
    std::vector<std::atomic<int>> count(kThreads * kParts);
    std::atomic<int> ready{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
      threads.emplace_back([&, t] {
        ready.fetch_add(1);
        while (ready.load() < kThreads) {  // all start at once: the most contention
        }
        for (int p; (p = q.take(t)) >= 0;) count[p].fetch_add(1);
      });
    for (auto& th : threads) th.join();
    for (int p = 0; p < kThreads * kParts; ++p) ASSERT_EQ(count[p].load(), 1) << "part " << p;
  }
}

TEST(PartQueues, RemembersWhoTookEachPartUntilTheNextRound) {
  PartQueues q;
  q.reset(2, 3);  // before any round: each part its queue's
  ASSERT_EQ(q.parts(), 6);
  for (int p = 0; p < 6; ++p) EXPECT_EQ(q.owner(p), p / 3) << p;
  // thread 1 takes its own three and then thread 0's last one
  for (int expected : {3, 4, 5, 2}) EXPECT_EQ(q.take(1), expected);
  for (int expected : {0, 1, -1}) EXPECT_EQ(q.take(0), expected);
  const int after_first[] = {0, 0, 1, 1, 1, 1};
  for (int p = 0; p < 6; ++p) EXPECT_EQ(q.owner(p), after_first[p]) << p;
  // a reset keeps the owners (the passes before the next round read them); a new shape
  // starts again from the queues
  q.reset(2, 3);
  EXPECT_EQ(q.owner(2), 1);
  EXPECT_EQ(q.take(0), 0);
  EXPECT_EQ(q.take(0), 1);
  EXPECT_EQ(q.take(0), 2);  // thread 0's own again, and now its owner
  EXPECT_EQ(q.owner(2), 0);
  q.reset(3, 2);
  ASSERT_EQ(q.parts(), 6);
  for (int p = 0; p < 6; ++p) EXPECT_EQ(q.owner(p), p / 2) << p;
}

}  // namespace
