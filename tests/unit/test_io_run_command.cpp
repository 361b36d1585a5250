// The built `tdem run` end to end: outputs and exit codes (docs/INPUT.md).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_scenario_helpers.hpp"

namespace {

namespace fs = std::filesystem;
using tdem::test::ScratchDir;

/// Runs `tdem ARGS`, output into DIR/tdem.out; returns the exit code.
int tdem_run(const ScratchDir& dir, const std::string& args) {
  const std::string cmd =
      std::string("\"") + TDEM_BINARY + "\" " + args + " >\"" + dir.file("tdem.out") + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string output(const ScratchDir& dir) {
  return tdem::test::read_text(dir.file("tdem.out"));
}

TEST(RunCommand, WritesTheRunFolderAndRefusesToOverwriteIt) {
  ScratchDir dir;
  const std::string scenario = dir.write("tiny.toml", std::string(tdem::test::kTinyScenario3D) +
                                                          "[output]\nsnapshot_interval = 5e-4\n");
  const std::string out = dir.file("run");
  ASSERT_EQ(tdem_run(dir, "run \"" + scenario + "\" --out \"" + out + "\""), 0) << output(dir);
  const std::string log = output(dir);
  EXPECT_NE(log.find("Rayleigh time"), std::string::npos) << log;
  EXPECT_NE(log.find("Hertz collision time"), std::string::npos) << log;
  EXPECT_NE(log.find("closure error"), std::string::npos) << log;
  EXPECT_NE(log.find("heat taken up by wall \"floor\""), std::string::npos) << log;
  for (const char* f : {"snapshot_000000.csv", "snapshot_000001.csv", "snapshot_000002.csv",
                        "energy.csv", "run.log", "scenario.resolved.toml", "summary.json"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  const auto summary =
      nlohmann::json::parse(tdem::test::read_text((fs::path(out) / "summary.json").string()));
  EXPECT_EQ(summary["status"], "completed");
  EXPECT_GE(summary["time"].get<double>(), 0.001 * (1 - 1e-9));
  EXPECT_EQ(summary["walls"][0]["name"], "floor");

  // again without --force: refused, nothing touched
  const auto stamp = fs::last_write_time(fs::path(out) / "summary.json");
  EXPECT_EQ(tdem_run(dir, "run \"" + scenario + "\" --out \"" + out + "\""), 2) << output(dir);
  EXPECT_NE(output(dir).find("--force"), std::string::npos) << output(dir);
  EXPECT_EQ(fs::last_write_time(fs::path(out) / "summary.json"), stamp);
  // with --force: replaced
  EXPECT_EQ(tdem_run(dir, "run \"" + scenario + "\" --out \"" + out + "\" --force"), 0)
      << output(dir);
}

TEST(RunCommand, BadScenarioExitsWithTwoAndCreatesNoFolder) {
  ScratchDir dir;
  std::string text = tdem::test::kTinyScenario3D;
  text.replace(text.find("youngs_modulus = 1e7"), 20, "poisson_ratio = 0.7");
  const std::string scenario = dir.write("bad.toml", text);
  const std::string out = dir.file("run");
  EXPECT_EQ(tdem_run(dir, "run \"" + scenario + "\" --out \"" + out + "\""), 2);
  EXPECT_NE(output(dir).find("bad.toml:8: 'material.poisson_ratio': 0.7 is out of range"),
            std::string::npos)
      << output(dir);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(tdem_run(dir, "run \"" + dir.file("missing.toml") + "\" --out \"" + out + "\""), 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(RunCommand, UnstableThermalStepExitsWithTwoBeforeTheRun) {
  ScratchDir dir;
  std::string text = tdem::test::kTinyScenario3D;
  // the two spheres touch (overlap 5e-4 R, inside the tolerance) and conduct
  text.replace(text.find("[0.003, 0, 0.001]"), 17, "[0.0019995, 0, 0.001]");
  text += "[thermal]\ninterval = 1000000000\n";
  const std::string out = dir.file("run");
  EXPECT_EQ(tdem_run(dir, "run \"" + dir.write("t.toml", text) + "\" --out \"" + out + "\""), 2)
      << output(dir);
  EXPECT_NE(output(dir).find("stability limit"), std::string::npos) << output(dir);
  EXPECT_FALSE(fs::exists(out));
}

TEST(RunCommand, NumericalTroubleExitsWithThreeAndKeepsTheOutputs) {
  ScratchDir dir;
  // a heat capacity so small that the first contact breaks the explicit thermal limit
  std::string text = tdem::test::kTinyScenario3D;
  text.replace(text.find("youngs_modulus = 1e7"), 20, "youngs_modulus = 1e7\nspecific_heat = 1e-9");
  text.replace(text.find("positions"), 9, "velocity = [0, 0, -0.5]\npositions");
  text.replace(text.find("normal = [0, 0, 1]"), 18,
               "normal = [0, 0, 1]\nthermal = \"fixed_temperature\"\ntemperature = 300");
  const std::string out = dir.file("run");
  EXPECT_EQ(tdem_run(dir, "run \"" + dir.write("t.toml", text) + "\" --out \"" + out + "\""), 3)
      << output(dir);
  const auto summary =
      nlohmann::json::parse(tdem::test::read_text((fs::path(out) / "summary.json").string()));
  EXPECT_EQ(summary["status"], "numerical_error");
  EXPECT_TRUE(fs::exists(fs::path(out) / "energy.csv"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "snapshot_000001.csv"));
}

}  // namespace
