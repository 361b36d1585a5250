// The plot scripts (scripts/plot_run.py, scripts/plot_study.py) on synthetic run and study
// folders written by tests/scripts/make_plot_fixtures.py. Skipped where /usr/bin/python3 or
// Debian's python3-matplotlib / python3-numpy are missing (scripts/install-deps.sh installs
// them).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "../unit/test_scenario_helpers.hpp"

namespace {

namespace fs = std::filesystem;
using tdem::test::ScratchDir;

const std::string kPython = "/usr/bin/python3";
const std::string kSource = TDEM_SOURCE_DIR;

/// Runs a shell command, its output going to `log`; returns the exit status.
int run(const std::string& command, const std::string& log) {
  const int rc = std::system((command + " > '" + log + "' 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

bool plotting_available() {
  if (!fs::exists(kPython)) return false;
  return std::system((kPython + " -c 'import matplotlib, numpy' > /dev/null 2>&1").c_str()) == 0;
}

#define SKIP_WITHOUT_MATPLOTLIB()                                \
  if (!plotting_available())                                     \
  GTEST_SKIP() << kPython                                        \
               << " with matplotlib and numpy is not available " \
                  "(scripts/install-deps.sh installs python3-matplotlib)"

std::string fixture(const std::string& args) {
  return kPython + " '" + kSource + "/tests/scripts/make_plot_fixtures.py' " + args;
}
std::string script(const std::string& name, const std::string& dir) {
  return kPython + " '" + kSource + "/scripts/" + name + "' '" + dir + "'";
}

/// A PNG file that is more than a blank header: signature and a plausible size.
void expect_png(const fs::path& p) {
  ASSERT_TRUE(fs::exists(p)) << p;
  EXPECT_GT(fs::file_size(p), 20000u) << p;
  std::ifstream in(p, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG") << p;
}

TEST(PlotScripts, RunFiguresFor2DAnd3DRuns) {
  SKIP_WITHOUT_MATPLOTLIB();
  ScratchDir dir;
  const std::string log = dir.file("log.txt");
  for (const char* dim : {"2", "3"}) {
    const std::string out = dir.file(std::string("run") + dim);
    ASSERT_EQ(run(fixture("run '" + out + "' --dim " + dim), log), 0) << tdem::test::read_text(log);
    ASSERT_EQ(run(script("plot_run.py", out), log), 0) << tdem::test::read_text(log);
    for (const char* png : {"probe_temperatures.png", "temperature_map.png", "energy.png"})
      expect_png(fs::path(out) / "figures" / png);
    for (const auto& e : fs::directory_iterator(fs::path(out) / "figures"))  // atomic saves
      EXPECT_FALSE(e.path().filename().string().ends_with(".tmp")) << e.path();
  }
}

TEST(PlotScripts, MissingInputsAreSkippedAndAMissingFolderIsAnError) {
  SKIP_WITHOUT_MATPLOTLIB();
  ScratchDir dir;
  const std::string log = dir.file("log.txt");
  const std::string out = dir.file("run");
  ASSERT_EQ(run(fixture("run '" + out + "' --no-energy --no-snapshots"), log), 0);
  ASSERT_EQ(run(script("plot_run.py", out), log), 0) << tdem::test::read_text(log);
  expect_png(fs::path(out) / "figures" / "probe_temperatures.png");
  EXPECT_FALSE(fs::exists(fs::path(out) / "figures" / "energy.png"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "figures" / "temperature_map.png"));
  const std::string text = tdem::test::read_text(log);
  EXPECT_NE(text.find("skipped energy.png"), std::string::npos) << text;
  EXPECT_NE(text.find("skipped temperature_map.png"), std::string::npos) << text;

  // without summary.json the relaxation rows are found by their stage label
  fs::remove(fs::path(out) / "summary.json");
  EXPECT_EQ(run(script("plot_run.py", out), log), 0) << tdem::test::read_text(log);

  // a broken input is a failure (exit 1), a missing folder an error (exit 2)
  dir.write("run/probes.csv", "stage,temperature\nrelax,300\n");
  EXPECT_EQ(run(script("plot_run.py", out), log), 1);
  EXPECT_NE(tdem::test::read_text(log).find("no 'time' column"), std::string::npos);
  EXPECT_EQ(run(script("plot_run.py", dir.file("nowhere")), log), 2);
  EXPECT_NE(tdem::test::read_text(log).find("does not exist"), std::string::npos);
}

TEST(PlotScripts, StudyFigureSideBySide) {
  SKIP_WITHOUT_MATPLOTLIB();
  ScratchDir dir;
  const std::string log = dir.file("log.txt");
  const std::string out = dir.file("study");
  ASSERT_EQ(run(fixture("study '" + out + "'"), log), 0) << tdem::test::read_text(log);
  ASSERT_EQ(run(script("plot_study.py", out), log), 0) << tdem::test::read_text(log);
  expect_png(fs::path(out) / "figures" / "systems_side_by_side.png");
  EXPECT_EQ(run(script("plot_study.py", dir.file("nowhere")), log), 2);
  // a system whose run folder is missing gets an empty panel, the figure is still made
  fs::remove_all(fs::path(out) / "runs" / "system_b");
  fs::remove(fs::path(out) / "figures" / "systems_side_by_side.png");
  EXPECT_EQ(run(script("plot_study.py", out), log), 0) << tdem::test::read_text(log);
  expect_png(fs::path(out) / "figures" / "systems_side_by_side.png");
}

}  // namespace
