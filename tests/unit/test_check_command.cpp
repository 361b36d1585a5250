// The built `tdem check` and `tdem run` on good and malformed scenarios: exit code 2, the
// one-line message naming file, line and key, and no run folder (docs/INPUT.md).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "test_scenario_helpers.hpp"

namespace {

namespace fs = std::filesystem;
using tdem::test::ScratchDir;

/// Runs `cd DIR && tdem ARGS` with stdout and stderr into DIR/../NAME.out (outside DIR, so
/// that DIR holds only what tdem wrote); returns the exit code.
int tdem_in(const ScratchDir& dir, const std::string& args) {
  const std::string cmd = "cd \"" + dir.file("work") + "\" && \"" + TDEM_BINARY + "\" " + args +
                          " >\"" + dir.file("tdem.out") + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string output(const ScratchDir& dir) {
  return tdem::test::read_text(dir.file("tdem.out"));
}

/// Names of the entries of a folder.
std::set<std::string> listing(const fs::path& folder) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(folder)) out.insert(e.path().filename().string());
  return out;
}

struct BadScenario {
  const char* name;
  std::string text;
  const char* expected;  // the start of the message after "tdem: error: "
};

void PrintTo(const BadScenario& c, std::ostream* os) {
  *os << c.name;
}

std::string tiny_with(const std::string& from, const std::string& to) {
  std::string text = tdem::test::kTinyScenario3D;
  text.replace(text.find(from), from.size(), to);
  return text;
}

std::vector<BadScenario> bad_scenarios() {
  return {
      {"SyntaxError", tiny_with("dimension = 3", "dimension = = 3"), "bad.toml:3: syntax error"},
      {"PoissonRatio", tiny_with("youngs_modulus = 1e7", "poisson_ratio = 0.5"),
       "bad.toml:8: 'material.poisson_ratio': 0.5 is out of range; expected -1 < nu < 0.5"},
      {"UnstableTimeStep", tiny_with("duration = 0.001", "duration = 0.001\ndt = 1e-4"),
       "bad.toml:5: 'simulation.dt': 0.0001 s is above the stable limit"},
      {"Overlap", tiny_with("[0.003, 0, 0.001]", "[0.001, 0, 0.001]"),
       "bad.toml:19: 'particles.positions': particle 1 (entry 1"},
      {"OutsideWall", tiny_with("[0.003, 0, 0.001]", "[0.003, 0, -0.01]"),
       "bad.toml:19: 'particles.positions': particle 1"},
      {"HugeRadius", tiny_with("radius = 0.001", "radius = 1e308"),
       "bad.toml:18: 'particles.radius': 1e+308 is too large"},
      {"AbsurdCount",
       tiny_with("radius = 0.001\npositions = [[0, 0, 0.001], [0.003, 0, 0.001]]",
                 "source = \"lattice\"\nspacing = 0.002\ncounts = [1000000, 1000000, 1000000]"),
       "bad.toml:20: 'particles.counts': would make 1e+18 particles"},
      {"BinaryJunk",
       std::string("\x7f"
                   "ELF\x02\x01\x01\0\0\0",
                   10),
       "bad.toml:1: binary data (byte 0x02)"},
      {"Empty", "", "bad.toml:1: the file is empty"},
  };
}

class CheckAndRunRefuse : public ::testing::TestWithParam<BadScenario> {};

TEST_P(CheckAndRunRefuse, ExitTwoWithOneLineAndNoRunFolder) {
  const BadScenario& c = GetParam();
  ScratchDir dir;
  fs::create_directories(dir.file("work"));
  dir.write("work/bad.toml", c.text);
  const std::string expected = std::string("tdem: error: ") + c.expected;

  EXPECT_EQ(tdem_in(dir, "check bad.toml"), 2) << output(dir);
  std::string out = output(dir);
  EXPECT_EQ(out.rfind(expected, 0), 0u) << out;
  EXPECT_EQ(out.find('\n'), out.size() - 1) << "not one line: " << out;
  EXPECT_EQ(listing(dir.file("work")), std::set<std::string>{"bad.toml"});

  EXPECT_EQ(tdem_in(dir, "run bad.toml --out run --no-plots"), 2) << output(dir);
  out = output(dir);
  EXPECT_EQ(out.rfind(expected, 0), 0u) << out;
  EXPECT_EQ(out.find('\n'), out.size() - 1) << "not one line: " << out;
  EXPECT_FALSE(fs::exists(dir.file("work/run")));
  EXPECT_EQ(listing(dir.file("work")), std::set<std::string>{"bad.toml"});
}

INSTANTIATE_TEST_SUITE_P(Binary, CheckAndRunRefuse, ::testing::ValuesIn(bad_scenarios()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(CheckCommand, ValidScenarioPrintsTheSummaryAndWritesNothing) {
  ScratchDir dir;
  fs::create_directories(dir.file("work"));
  dir.write("work/ok.toml", tdem::test::kTinyScenario3D);
  ASSERT_EQ(tdem_in(dir, "check ok.toml"), 0) << output(dir);
  const std::string out = output(dir);
  for (const char* part :
       {"ok.toml: ok, ready to run", "3D, 2 particles in 1 block", "materials: iron",
        "walls: floor (plane)", "stages: run (run, 0.001 s)", "time step dt = ",
        "(automatic, Hertz collision time / 50); stable limit ", "thermal step "})
    EXPECT_NE(out.find(part), std::string::npos) << part << " missing in:\n" << out;
  EXPECT_EQ(listing(dir.file("work")), std::set<std::string>{"ok.toml"});
}

TEST(CheckCommand, EmbeddedDefaultAndExamplesPass) {
  ScratchDir dir;
  fs::create_directories(dir.file("work"));
  EXPECT_EQ(tdem_in(dir, "check"), 0) << output(dir);
  EXPECT_NE(output(dir).find("800 particles"), std::string::npos) << output(dir);
  for (const char* example :
       {"die_fill_3d.toml", "settling_2d.toml", "hysteretic_settling_3d.toml"}) {
    const std::string path = std::string(TDEM_SOURCE_DIR) + "/examples/" + example;
    EXPECT_EQ(tdem_in(dir, "check \"" + path + "\""), 0) << output(dir);
  }
  EXPECT_TRUE(listing(dir.file("work")).empty());
}

TEST(CheckCommand, UnstableThermalStepAndMissingFileExitTwo) {
  ScratchDir dir;
  fs::create_directories(dir.file("work"));
  std::string text = tiny_with("[0.003, 0, 0.001]", "[0.0019995, 0, 0.001]");
  dir.write("work/t.toml", text + "[thermal]\ninterval = 1000000000\n");
  EXPECT_EQ(tdem_in(dir, "check t.toml"), 2) << output(dir);
  EXPECT_EQ(output(dir).rfind("tdem: error: t.toml:21: 'thermal.interval': the thermal step", 0),
            0u)
      << output(dir);
  EXPECT_EQ(tdem_in(dir, "check missing.toml"), 2) << output(dir);
  EXPECT_NE(output(dir).find("missing.toml: no such scenario file"), std::string::npos)
      << output(dir);
  EXPECT_EQ(listing(dir.file("work")), std::set<std::string>{"t.toml"});
}

}  // namespace
