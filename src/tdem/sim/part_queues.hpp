#pragma once
// Which thread runs which part of the pair kernel. Thread t first runs its own parts,
// [t k, (t + 1) k) in order: about the rows of the particles that its share of the static
// particle passes (records, reduction; split by particles, the parts by pairs) covers,
// and the same rows as in the step before, so that their list slots, history and
// accumulators stay in its core's caches. A thread whose own parts are done takes the
// last part left in another thread's queue, so that a core slowed by other work runs
// fewer parts. The queues remember who ran each part (owner): the particle passes give
// each thread the rows of the parts it ran, so that they too follow the cores' speeds.
// Each part has its own accumulators, reduced in part order: the results do not depend on
// who ran what.
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace tdem {

class PartQueues {
 public:
  /// nq queues of k parts each (queue q: parts [q k, (q + 1) k)), all parts untaken. The
  /// owners stay those of the last round; with a new shape, each part's queue.
  void reset(int nq, int k) {
    if (nq != m_nq) {
      m_queues = std::make_unique<Queue[]>(nq);
      m_nq = nq;
    }
    if (k != m_k || m_owner.size() != static_cast<std::size_t>(nq) * k) {
      m_owner.resize(static_cast<std::size_t>(nq) * k);
      for (std::size_t part = 0; part < m_owner.size(); ++part)
        m_owner[part] = static_cast<int>(part) / k;
    }
    m_k = k;
    for (int q = 0; q < nq; ++q) m_queues[q].ends.store(pack(0, k), std::memory_order_relaxed);
  }
  /// The next part for thread t: the front of its own queue, else the back of another's
  /// (the nearest first), or -1 when every part is taken.
  int take(int t) {
    if (t < m_nq) {
      const int own = pop(t, true);
      if (own >= 0) return m_owner[own] = t, own;
    }
    for (int d = 1; d <= m_nq; ++d) {
      const int q = (t + d) % m_nq;
      const int stolen = pop(q, false);
      if (stolen >= 0) return m_owner[stolen] = t, stolen;
    }
    return -1;
  }
  /// All parts (nq k).
  int parts() const { return static_cast<int>(m_owner.size()); }
  /// The thread that took part `part` in the last round (before any: its queue's).
  int owner(int part) const { return m_owner[part]; }

 private:
  // a queue's untaken parts are [front, back): both in one word, so that the owner (front)
  // and a thief (back) can never take the same part
  static std::uint32_t pack(std::uint32_t front, std::uint32_t back) { return front << 16 | back; }
  static std::uint32_t front(std::uint32_t ends) { return ends >> 16; }
  static std::uint32_t back(std::uint32_t ends) { return ends & 0xffffu; }
  int pop(int q, bool from_front) {
    std::atomic<std::uint32_t>& ends = m_queues[q].ends;
    std::uint32_t e = ends.load(std::memory_order_relaxed);
    while (front(e) < back(e)) {  // (a failed exchange reloads e)
      const std::uint32_t next =
          from_front ? pack(front(e) + 1, back(e)) : pack(front(e), back(e) - 1);
      // (relaxed: the parallel region's closing barrier orders the parts' results)
      if (ends.compare_exchange_weak(e, next, std::memory_order_relaxed))
        return q * m_k + static_cast<int>(from_front ? front(e) : back(e) - 1);
    }
    return -1;
  }
  struct alignas(64) Queue {  // one cache line each: the threads poll their own
    std::atomic<std::uint32_t> ends{0};
  };
  std::unique_ptr<Queue[]> m_queues;
  std::vector<int> m_owner;  // per part (each written by its taker, read after the round)
  int m_nq = 0;
  int m_k = 0;
};

}  // namespace tdem
