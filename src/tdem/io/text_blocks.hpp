#pragma once
// Text of many rows, formatted on several threads block by block and handed on in row order:
// the snapshot writers (a snapshot of 1e6 particles is ~150 MB of CSV and ~230 MB of ASCII
// VTU). The text goes to a sink piece by piece (a file being written, or a string), so it is
// never held whole in memory, and the blocks' buffers are reused: a fresh allocation of that
// size costs more in page faults than the formatting (docs/BENCHMARKS.md, "Snapshots").
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <exception>
#include <functional>
#include <string_view>
#include <vector>

namespace tdem::io {

/// Where text goes, piece by piece.
using TextSink = std::function<void(std::string_view)>;

/// Rows per block of format_in_blocks.
inline constexpr std::size_t kTextBlockRows = 4096;

/// Formats rows [0, n) in blocks of kTextBlockRows rows on `threads` threads and hands the
/// text of the blocks to `sink` in row order, so the text is the same for any thread count.
/// format(lo, hi, buffer) appends the text of rows [lo, hi) to buffer (a fmt::memory_buffer).
/// Each round formats 2 x threads blocks, then hands them on; the buffers are reused from
/// round to round. An exception of format (memory running out) is rethrown after the round,
/// one of sink's stops the writing: nothing escapes the OpenMP region.
template <class Format>
void format_in_blocks(std::size_t n, int threads, const Format& format, const TextSink& sink) {
  threads = std::max(threads, 1);
  const std::size_t blocks_per_round = threads == 1 ? 1 : 2 * static_cast<std::size_t>(threads);
  std::vector<fmt::memory_buffer> buffers(blocks_per_round);
  for (std::size_t first = 0; first < n; first += blocks_per_round * kTextBlockRows) {
    const auto blocks = static_cast<long>(
        std::min(blocks_per_round, (n - first + kTextBlockRows - 1) / kTextBlockRows));
    std::vector<std::exception_ptr> failed(blocks_per_round);
    auto one_block = [&](long b) {
      const std::size_t lo = first + static_cast<std::size_t>(b) * kTextBlockRows;
      try {
        buffers[b].clear();
        format(lo, std::min(n, lo + kTextBlockRows), buffers[b]);
      } catch (...) {
        failed[b] = std::current_exception();
      }
    };
    if (threads == 1 || blocks == 1) {
      for (long b = 0; b < blocks; ++b) one_block(b);
    } else {
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
      for (long b = 0; b < blocks; ++b) one_block(b);
    }
    for (const auto& e : failed)
      if (e) std::rethrow_exception(e);
    for (long b = 0; b < blocks; ++b) sink(std::string_view(buffers[b].data(), buffers[b].size()));
  }
}

}  // namespace tdem::io
