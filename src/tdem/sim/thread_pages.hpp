#pragma once
// Buffers that one thread writes in the step's hot loops, kept on memory pages of their own.
//
// Why: a core's hardware prefetchers fetch lines ahead of those it touches, up to the end of
// their 4 KB page but not beyond. When two threads' buffers lie next to each other, the
// core working at the end of its buffer keeps pulling the first lines of the other thread's
// buffer out of that core's cache while that thread writes them: false sharing without a
// shared line. On the benchmark machine (two cores with separate caches, 230-260 ns to move
// a line between them) the thread whose pair kernel buffer followed the other's ran 1.6x
// slower per list slot while the other thread worked; gaps of 64-256 bytes between the
// buffers did not help, separate pages did (docs/BENCHMARKS.md).
#include <cstddef>
#include <new>
#include <vector>

namespace tdem {

/// Bytes of a memory page: what hardware prefetchers do not cross.
inline constexpr std::size_t kPageBytes = 4096;

/// Allocates whole pages, page-aligned: the vector's elements share no page with any other
/// allocation.
template <class T>
struct PageAllocator {
  using value_type = T;
  PageAllocator() = default;
  template <class U>
  PageAllocator(const PageAllocator<U>&) {}  // NOLINT: converting, as allocators are
  static std::size_t bytes(std::size_t n) {
    return (n * sizeof(T) + kPageBytes - 1) / kPageBytes * kPageBytes;
  }
  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new (bytes(n), std::align_val_t{kPageBytes}));
  }
  void deallocate(T* p, std::size_t n) {
    ::operator delete (p, bytes(n), std::align_val_t{kPageBytes});
  }
  template <class U>
  bool operator==(const PageAllocator<U>&) const {
    return true;
  }
};

/// A vector on pages of its own.
template <class T>
using PageVector = std::vector<T, PageAllocator<T>>;

/// One buffer per thread, each starting on a page of its own and padded to whole pages.
template <class T>
class PerThread {
 public:
  std::size_t size() const { return m_items.size(); }
  void resize(std::size_t n) { m_items.resize(n); }
  /// n buffers, each a copy of `value`.
  void assign(std::size_t n, const T& value) { m_items.assign(n, Item{value}); }
  T& operator[](std::size_t t) { return m_items[t].value; }
  const T& operator[](std::size_t t) const { return m_items[t].value; }

 private:
  struct alignas(kPageBytes) Item {
    T value;
  };
  std::vector<Item> m_items;  // (std::allocator honours the alignment: C++17 aligned new)
};

}  // namespace tdem
