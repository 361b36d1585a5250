// The built `tdem run` end to end: outputs and exit codes (docs/INPUT.md).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "test_scenario_helpers.hpp"

namespace {

namespace fs = std::filesystem;
using tdem::test::ScratchDir;

/// Runs `tdem ARGS`, output into DIR/tdem.out; returns the exit code. A run is made without
/// figures unless plots is set (they take a second or two of matplotlib each).
int tdem_run(const ScratchDir& dir, const std::string& args, bool plots = false) {
  const std::string extra = !plots && args.starts_with("run") ? " --no-plots" : "";
  const std::string cmd = std::string("\"") + TDEM_BINARY + "\" " + args + extra + " >\"" +
                          dir.file("tdem.out") + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string output(const ScratchDir& dir) {
  return tdem::test::read_text(dir.file("tdem.out"));
}

nlohmann::json read_summary(const std::string& out) {
  return nlohmann::json::parse(tdem::test::read_text((fs::path(out) / "summary.json").string()));
}

/// fill -> impact -> relax in a 6 mm die: 30 disks, the upper ones start at 400 K.
const char* kTinyStages2D = R"([simulation]
dimension = 2
impact_speed = 1.0
seed = 3

[thermal]
interval = 5

[[material]]
name = "iron"
youngs_modulus = 1e7
restitution = 0.3
friction = 0.5

[[wall]]
name = "floor"
point = [0, 0]
normal = [0, 1]
material = "iron"

[[wall]]
name = "left"
point = [0, 0]
normal = [1, 0]
material = "iron"

[[wall]]
name = "right"
point = [0.006, 0]
normal = [-1, 0]
material = "iron"

[[wall]]
name = "punch"
point = [0, 0.0125]
normal = [0, -1]
material = "iron"

[[particles]]
source = "random"
material = "iron"
box_min = [0, 0]
box_max = [0.006, 0.012]
count = 30
radius = 0.0004

[[region]]
min = [0, 0.004]
max = [0.006, 0.012]
temperature = 400

[[stage]]
type = "fill"
quiet_speed = 0.01
check_interval = 0.001
duration = 0.2

[[stage]]
type = "impact"
name = "strike"
hammer = "punch"
hammer_mass = 0.005
hammer_speed = 0.1
quiet_speed = 0.01
duration = 0.05

[[stage]]
type = "relax"
duration = 100

[[probe]]
name = "low"
point = [0.003, 0.0005]

[[probe]]
name = "band"
box_min = [0, 0]
box_max = [0.006, 0.002]

[output]
progress_interval = 0
)";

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

// The hysteretic-law example end to end: its plastic work is heat in the ledger, in
// energy.csv and in summary.json, and scenario.resolved.toml reads back.
TEST(RunCommand, HystereticExampleBooksPlasticHeat) {
  ScratchDir dir;
  const std::string out = dir.file("hyst");
  const std::string example =
      std::string(TDEM_SOURCE_DIR) + "/examples/hysteretic_settling_3d.toml";
  ASSERT_EQ(tdem_run(dir, "run \"" + example + "\" --out \"" + out + "\""), 0) << output(dir);
  const nlohmann::json s = read_summary(out);
  const double plastic = s["heat_generated"]["plastic"].get<double>();
  EXPECT_GT(plastic, 0.0);
  EXPECT_DOUBLE_EQ(s["ledger"]["plastic_heat"].get<double>(), plastic);
  EXPECT_EQ(s["ledger"]["cold_work"].get<double>(), 0.0);  // (all of it becomes heat)
  EXPECT_NEAR(s["heat_generated"]["total"].get<double>(),
              plastic + s["heat_generated"]["friction"].get<double>(), 1e-12 * plastic);
  EXPECT_LT(std::abs(s["relative_closure_error"].get<double>()), 1e-6);
  // energy.csv's last row carries the same plastic heat
  std::ifstream csv((fs::path(out) / "energy.csv").string());
  std::string header, line, last;
  std::getline(csv, header);
  while (std::getline(csv, line)) last = line;
  std::vector<std::string> names, values;
  for (auto* v : {&header, &last}) {
    std::stringstream ss(*v);
    for (std::string f; std::getline(ss, f, ',');) (v == &header ? names : values).push_back(f);
  }
  const auto col = std::find(names.begin(), names.end(), "plastic_heat") - names.begin();
  ASSERT_LT(static_cast<std::size_t>(col), values.size()) << header;
  EXPECT_NEAR(std::stod(values[col]), plastic, 1e-9 * plastic);
  EXPECT_EQ(tdem_run(dir, "check \"" + (fs::path(out) / "scenario.resolved.toml").string() + "\""),
            0)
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

TEST(RunCommand, StagedRunWritesProbesAndStageSummaries) {
  ScratchDir dir;
  const std::string scenario = dir.write("stages.toml", kTinyStages2D);
  const std::string out = dir.file("run");
  ASSERT_EQ(tdem_run(dir, "run \"" + scenario + "\" --out \"" + out + "\""), 0) << output(dir);
  EXPECT_NE(output(dir).find("stage 3/3 relax (relax) begins"), std::string::npos) << output(dir);

  const std::string probes = tdem::test::read_text((fs::path(out) / "probes.csv").string());
  ASSERT_EQ(probes.substr(0, probes.find('\n')), "stage,time,low,band");
  for (const char* stage : {"\nfill,0,", "\nstrike,", "\nrelax,"})
    EXPECT_NE(probes.find(stage), std::string::npos) << stage;
  long relax_rows = 0;
  for (std::size_t pos = probes.find('\n'); pos != std::string::npos;
       pos = probes.find('\n', pos + 1)) {
    const std::size_t end = probes.find('\n', pos + 1);
    if (end == std::string::npos) break;
    const std::string row = probes.substr(pos + 1, end - pos - 1);
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), 3) << row;
    relax_rows += row.starts_with("relax,");
  }
  EXPECT_GT(relax_rows, 20);  // 10 samples per decade from the first sample to 100 s

  const auto s = read_summary(out);
  EXPECT_EQ(s["status"], "completed");
  ASSERT_EQ(s["stages"].size(), 3u);
  const char* names[] = {"fill", "strike", "relax"};
  const char* kinds[] = {"fill", "impact", "relax"};
  for (int k = 0; k < 3; ++k) {
    const auto& st = s["stages"][k];
    EXPECT_EQ(st["name"], names[k]);
    EXPECT_EQ(st["kind"], kinds[k]);
    for (const char* key :
         {"start_time", "end_time", "steps", "solver_iterations", "end_reason", "friction_heat",
          "damping_heat", "hammer_peak_force", "closure_error", "reequilibrations",
          "solid_fraction", "coordination", "wall_clock", "loop_clock"})
      EXPECT_TRUE(st.contains(key)) << key;
    // the stepping is part of the stage: it leaves out the opening samples and the closing
    // outputs (each stage ends with a snapshot)
    EXPECT_GT(st["loop_clock"].get<double>(), 0.0) << names[k];
    EXPECT_LT(st["loop_clock"].get<double>(), st["wall_clock"].get<double>()) << names[k];
  }
  EXPECT_EQ(s["stages"][0]["end_reason"], "quiet");
  EXPECT_GT(s["stages"][1]["hammer_peak_force"].get<double>(), 0.0);
  EXPECT_GT(s["stages"][2]["solver_iterations"].get<long>(), 0);
  EXPECT_EQ(s["stages"][2]["end_reason"], "duration");
  EXPECT_DOUBLE_EQ(s["stages"][2]["start_time"].get<double>(),
                   s["stages"][1]["end_time"].get<double>());
  EXPECT_GT(s["solid_fraction"].get<double>(), 0.3);
  EXPECT_LT(s["solid_fraction"].get<double>(), 1.0);
  EXPECT_GT(s["coordination"].get<double>(), 1.0);
  EXPECT_GT(s["heat_generated"]["total"].get<double>(), 0.0);
  EXPECT_GE(s["temperature"]["peak"].get<double>(), s["temperature"]["max"].get<double>());
  EXPECT_NEAR(s["temperature"]["mean"].get<double>(), 366.7, 1.0);
  ASSERT_EQ(s["probes"].size(), 2u);
  for (const auto& p : s["probes"]) {
    EXPECT_EQ(p["position"].size(), 2u);
    EXPECT_GT(p["members"].get<long>(), 0);
    EXPECT_EQ(p["fit_stage"], "relax");
    for (const char* key : {"A", "B", "R2", "t_half_s"}) EXPECT_TRUE(p[key].is_number()) << key;
    EXPECT_GT(p["n"].get<long>(), 2);
    EXPECT_GT(p["final_rise"].get<double>(), 1.0);  // the hot upper part warms the bottom
  }
  EXPECT_EQ(s["probes"][0]["kind"], "point");
  EXPECT_EQ(s["probes"][1]["kind"], "box");
  const std::string resolved =
      tdem::test::read_text((fs::path(out) / "scenario.resolved.toml").string());
  EXPECT_NE(resolved.find("name = \"strike\""), std::string::npos);
}

TEST(RunCommand, DefaultScenarioRunsFillImpactRelax) {
  ScratchDir dir;
  const std::string out = dir.file("default");
  ASSERT_EQ(tdem_run(dir, "run --out \"" + out + "\" --force"), 0) << output(dir);
  const auto s = read_summary(out);
  EXPECT_EQ(s["status"], "completed");
  ASSERT_EQ(s["stages"].size(), 3u);
  EXPECT_EQ(s["stages"][0]["end_reason"], "quiet");
  EXPECT_EQ(s["stages"][1]["kind"], "impact");
  EXPECT_EQ(s["stages"].back()["kind"], "relax");
  EXPECT_LT(std::abs(s["relative_closure_error"].get<double>()), 1e-3);
  // the punch compacts the bed and stays where it turned
  EXPECT_GT(s["solid_fraction"].get<double>(),
            s["stages"][0]["solid_fraction"].get<double>() + 0.02);
  ASSERT_EQ(s["probes"].size(), 4u);
  EXPECT_EQ(s["probes"][0]["name"], "y03mm");
  // heat from the blow crosses the compact: the bottom probe warms, on a log law over its rise
  EXPECT_GT(s["probes"][0]["final_rise"].get<double>(), 0.0);
  EXPECT_GT(s["probes"][0]["R2"].get<double>(), 0.9);
  EXPECT_GT(s["probes"][0]["t_half_s"].get<double>(), 0.0);
  EXPECT_TRUE(s["effective_conductivity"]["measured"].get<bool>());
  EXPECT_GT(s["effective_conductivity"]["diffusivity"].get<double>(), 0.0);
  for (const char* f : {"probes.csv", "energy.csv", "particles.pvd", "walls.pvd",
                        "snapshot_000000.vtu", "walls_000000.vtu"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  const std::string resolved =
      tdem::test::read_text((fs::path(out) / "scenario.resolved.toml").string());
  EXPECT_NE(resolved.find("hold_hammer = true"), std::string::npos);
  EXPECT_NE(resolved.find("fit_window = \"rise\""), std::string::npos);
}

TEST(RunCommand, VtkSnapshotsBesideTheCsvOnesAndForceCleansThemUp) {
  ScratchDir dir;
  const std::string scenario = dir.write("stages.toml", kTinyStages2D);
  const std::string out = dir.file("run");
  ASSERT_EQ(tdem_run(dir, "run \"" + scenario + "\" --out \"" + out + "\""), 0) << output(dir);
  const auto s = read_summary(out);
  ASSERT_GT(s["snapshots"].size(), 3u);
  for (const auto& snap : s["snapshots"]) {
    const std::string csv = snap["file"], vtu = snap["vtu"];
    EXPECT_EQ(csv.substr(0, csv.size() - 4), vtu.substr(0, vtu.size() - 4));
    EXPECT_TRUE(fs::exists(fs::path(out) / vtu)) << vtu;
  }
  const std::string pvd = tdem::test::read_text((fs::path(out) / "particles.pvd").string());
  EXPECT_EQ(std::count(pvd.begin(), pvd.end(), '\n') > 3, true);
  EXPECT_NE(pvd.find("snapshot_000000.vtu"), std::string::npos);
  const std::string vtu = tdem::test::read_text((fs::path(out) / "snapshot_000001.vtu").string());
  for (const char* array : {"\"radius\"", "\"velocity\"", "\"temperature\"", "\"heat_rate\""})
    EXPECT_NE(vtu.find(array), std::string::npos) << array;
  // the relax stage writes snapshots on its log time grid (one per decade by default)
  long relax_snaps = 0;
  const double relax_start = s["stages"][2]["start_time"].get<double>();
  for (const auto& snap : s["snapshots"]) relax_snaps += snap["time"].get<double>() > relax_start;
  EXPECT_GE(relax_snaps, 3);

  // a stale figure and extra snapshots from an earlier run are removed by --force
  fs::create_directories(fs::path(out) / "figures");
  { std::ofstream(fs::path(out) / "figures" / "energy.png") << "x"; }
  { std::ofstream(fs::path(out) / "snapshot_000999.vtu") << "x"; }
  { std::ofstream(fs::path(out) / "walls_000999.vtu") << "x"; }
  { std::ofstream(fs::path(out) / "notes.txt") << "mine"; }
  std::string text = kTinyStages2D;
  text.replace(text.find("progress_interval = 0"), 21, "progress_interval = 0\nvtk = false");
  ASSERT_EQ(
      tdem_run(dir, "run \"" + dir.write("novtk.toml", text) + "\" --out \"" + out + "\" --force"),
      0)
      << output(dir);
  EXPECT_FALSE(fs::exists(fs::path(out) / "snapshot_000999.vtu"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "walls_000999.vtu"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "particles.pvd"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "snapshot_000000.vtu"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "figures"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "notes.txt"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "snapshot_000000.csv"));
}

}  // namespace
