// The snapshot writers' streaming path: files written in pieces (AtomicFileWriter), rows
// formatted in blocks on several threads (format_in_blocks), and the same text as the
// one-piece writers for any thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "tdem/core/error.hpp"
#include "tdem/io/run_directory.hpp"
#include "tdem/io/snapshot_csv.hpp"
#include "tdem/io/text_blocks.hpp"
#include "tdem/io/vtk_writer.hpp"
#include "test_scenario_helpers.hpp"

namespace {

namespace fs = std::filesystem;
using tdem::io::AtomicFileWriter;
using tdem::io::kTextBlockRows;
using tdem::test::ScratchDir;

/// a == b, or where they first differ (gtest's diff of megabytes of text takes minutes).
::testing::AssertionResult same_text(const std::string& a, const std::string& b) {
  if (a == b) return ::testing::AssertionSuccess();
  const auto at = std::mismatch(a.begin(), a.end(), b.begin(), b.end()).first - a.begin();
  return ::testing::AssertionFailure()
         << "sizes " << a.size() << " and " << b.size() << ", first difference at byte " << at
         << ": \"" << a.substr(at, 40) << "\" against \"" << b.substr(at, 40) << "\"";
}

std::size_t files_in(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(IoAtomicFileWriter, PiecesBecomeTheFileAtCommitAndAnAbandonedWriteLeavesNoTrace) {
  ScratchDir dir;
  const fs::path target = dir.path() / "snapshot_000000.csv";
  tdem::io::write_file_atomically(target, "earlier");
  {
    AtomicFileWriter out(target);
    out.write("half of a file");
    // destroyed without commit, as when formatting throws half-way
  }
  EXPECT_EQ(tdem::test::read_text(target.string()), "earlier");
  EXPECT_EQ(files_in(dir.path()), 1u);  // no temporary file left
  {
    AtomicFileWriter out(target);
    out.write("new ");
    out.write("text");
    EXPECT_EQ(tdem::test::read_text(target.string()), "earlier");  // not yet
    out.commit();
  }
  EXPECT_EQ(tdem::test::read_text(target.string()), "new text");
  EXPECT_EQ(files_in(dir.path()), 1u);
}

TEST(IoAtomicFileWriter, MissingFolderIsAnOutputErrorNamingTheFile) {
  ScratchDir dir;
  const fs::path target = dir.path() / "gone" / "summary.json";
  try {
    AtomicFileWriter out(target);
    FAIL() << "no error";
  } catch (const tdem::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("summary.json"), std::string::npos) << e.what();
  }
}

TEST(IoTextBlocks, EveryRowOnceInOrderForAnyThreadCount) {
  // rows: more than one round of blocks on 3 threads, and a last block that is not full
  const std::size_t n = 7 * kTextBlockRows + 123;
  auto format = [](std::size_t lo, std::size_t hi, fmt::memory_buffer& out) {
    for (std::size_t k = lo; k < hi; ++k) fmt::format_to(std::back_inserter(out), "{}\n", k);
  };
  std::string expected;
  for (std::size_t k = 0; k < n; ++k) expected += std::to_string(k) + "\n";
  for (int threads : {1, 2, 3}) {
    std::string text;
    int pieces = 0;
    tdem::io::format_in_blocks(n, threads, format, [&](std::string_view piece) {
      text.append(piece);
      ++pieces;
    });
    EXPECT_TRUE(same_text(text, expected)) << threads << " threads";
    EXPECT_EQ(pieces, 8) << threads << " threads";  // one piece per block
  }
  // a block that fails: the error comes out of the call, not out of the OpenMP region
  for (int threads : {1, 2}) {
    auto failing = [&](std::size_t lo, std::size_t hi, fmt::memory_buffer& out) {
      if (lo == 3 * kTextBlockRows) throw std::runtime_error("out of memory");
      format(lo, hi, out);
    };
    std::string text;
    EXPECT_THROW(tdem::io::format_in_blocks(n, threads, failing,
                                            [&](std::string_view piece) { text.append(piece); }),
                 std::runtime_error);
    EXPECT_LT(text.size(), expected.size());
  }
  std::string none;
  tdem::io::format_in_blocks(0, 2, format, [&](std::string_view piece) { none.append(piece); });
  EXPECT_TRUE(none.empty());
}

/// 3 x kTextBlockRows + 5 spheres of two materials with distinct states (no setup: the
/// writers read the store only).
void fill(tdem::Simulation<3>& sim, int threads) {
  tdem::Material iron, glass;
  iron.name = "iron";
  glass.name = "glass";
  sim.materials.add(iron);
  sim.materials.add(glass);
  const std::size_t n = 3 * kTextBlockRows + 5;
  for (std::size_t k = 0; k < n; ++k) {
    const double s = static_cast<double>(k);
    const std::size_t i =
        sim.particles.add(tdem::Vec3{{1e-3 * std::sin(s), 1e-3 * std::cos(s), 1e-4 * s}},
                          5e-4 + 1e-8 * s, static_cast<int>(k % 2), 300.0 + std::sqrt(s));
    sim.particles.v[i] = tdem::Vec3{{0.1 * std::sin(2 * s), -0.3, 1.0 / (s + 1.0)}};
    sim.particles.w[i] = tdem::Vec3{{s / 7.0, -s / 3.0, 0.0}};
    sim.particles.heat_rate[i] = 1e-3 * std::cos(3 * s);
  }
  // ids not in storage order, as after the engine's spatial sort
  for (std::size_t k = 0; k < n; ++k)
    sim.particles.id[k] = static_cast<std::int64_t>((k * 7919) % n);
  sim.params.threads = threads;
}

TEST(IoSnapshotStreaming, CsvIsTheSameTextOnOneAndSeveralThreads) {
  tdem::Simulation<3> one, two, three;
  fill(one, 1);
  fill(two, 2);
  fill(three, 3);
  const std::string text = tdem::io::snapshot_csv<3>(one);
  EXPECT_TRUE(same_text(tdem::io::snapshot_csv<3>(two), text));
  EXPECT_TRUE(same_text(tdem::io::snapshot_csv<3>(three), text));
  // rows in id order, each once
  EXPECT_NE(text.find("\n0,"), std::string::npos);
  EXPECT_EQ(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')),
            one.particles.size() + 1);
  // and the file holds the same text
  ScratchDir dir;
  const fs::path file = dir.path() / "snapshot_000003.csv";
  tdem::io::write_snapshot_csv_file<3>(two, file);
  EXPECT_TRUE(same_text(tdem::test::read_text(file.string()), text));
}

TEST(IoSnapshotStreaming, VtuIsTheSameTextOnOneAndSeveralThreads) {
  tdem::Simulation<3> sim;
  fill(sim, 1);
  const std::vector<std::string> names{"iron", "glass"};
  for (const auto encoding : {tdem::io::VtkEncoding::ascii, tdem::io::VtkEncoding::raw_binary}) {
    const std::string whole = tdem::io::particles_vtu(sim.particles, 0.25, encoding, names);
    for (int threads : {1, 2, 3}) {
      std::string text;
      tdem::io::write_particles_vtu(sim.particles, 0.25, encoding, names, threads,
                                    [&](std::string_view piece) { text.append(piece); });
      EXPECT_TRUE(same_text(text, whole)) << threads << " threads";
    }
  }
}

}  // namespace
