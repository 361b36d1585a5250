// Run folder handling (refuse, force, atomic writes) and the output formats.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tdem/core/error.hpp"
#include "tdem/io/energy_csv.hpp"
#include "tdem/io/ledger_fields.hpp"
#include "tdem/io/run_directory.hpp"
#include "tdem/io/run_summary.hpp"
#include "tdem/io/snapshot_csv.hpp"
#include "tdem/scenario/scenario_builder.hpp"
#include "tdem/scenario/scenario_loader.hpp"
#include "test_scenario_helpers.hpp"

namespace {

namespace fs = std::filesystem;
using tdem::io::RunDirectory;
using tdem::test::ScratchDir;

TEST(IoRunDirectory, RefusesANonEmptyFolderUnlessForced) {
  ScratchDir dir;
  const std::string out = dir.file("run");
  EXPECT_NO_THROW(RunDirectory::check(out, false));  // does not exist yet
  EXPECT_FALSE(fs::exists(out));                     // check creates nothing
  RunDirectory::create(out, false).write_file("energy.csv", "time\n");
  EXPECT_THROW(RunDirectory::check(out, false), tdem::InputError);
  EXPECT_THROW(RunDirectory::create(out, false), tdem::InputError);
  EXPECT_NO_THROW(RunDirectory::check(out, true));
  // a file in the way
  dir.write("file", "x");
  EXPECT_THROW(RunDirectory::check(dir.file("file"), true), tdem::InputError);
}

TEST(IoRunDirectory, ForceRemovesOnlyOutputsOfAnEarlierRun) {
  ScratchDir dir;
  const std::string out = dir.file("run");
  fs::create_directories(out);
  dir.write("run/snapshot_000007.csv", "old");
  dir.write("run/summary.json", "{}");
  dir.write("run/.energy.csv.tmp", "half");
  dir.write("run/notes.txt", "mine");
  RunDirectory::create(out, true);
  EXPECT_FALSE(fs::exists(dir.file("run/snapshot_000007.csv")));
  EXPECT_FALSE(fs::exists(dir.file("run/summary.json")));
  EXPECT_FALSE(fs::exists(dir.file("run/.energy.csv.tmp")));
  EXPECT_TRUE(fs::exists(dir.file("run/notes.txt")));
}

TEST(IoRunDirectory, WritesAtomicallyWithoutLeftovers) {
  ScratchDir dir;
  const RunDirectory run = RunDirectory::create(dir.file("run"), false);
  run.write_file("summary.json", "first");
  run.write_file("summary.json", "second");
  EXPECT_EQ(tdem::test::read_text(dir.file("run/summary.json")), "second");
  int files = 0;
  for (const auto& e : fs::directory_iterator(run.path())) {
    ++files;
    EXPECT_FALSE(e.path().filename().string().ends_with(".tmp"));
  }
  EXPECT_EQ(files, 1);
}

TEST(IoEnergyCsv, HasEveryLedgerFieldTotalAndClosure) {
  tdem::io::EnergyCsv csv;
  tdem::EnergyLedger e;
  e.kinetic = 1.0;
  e.heat_particles = 0.5;
  csv.add(0.25, e, 1.25);
  const std::string& text = csv.text();
  const std::string header = text.substr(0, text.find('\n'));
  for (const auto& [name, member] : tdem::io::kLedgerFields)
    EXPECT_NE(header.find(name), std::string::npos) << name;
  EXPECT_TRUE(header.starts_with("time,"));
  EXPECT_TRUE(header.ends_with(",total,closure_error"));
  const std::string row = text.substr(text.find('\n') + 1);
  EXPECT_TRUE(row.starts_with("0.25,1,")) << row;
  EXPECT_TRUE(row.ends_with(",1.5,0.25\n")) << row;
  EXPECT_EQ(csv.rows(), 1);
}

TEST(IoSummary, IsValidJsonWithTheDocumentedKeys) {
  tdem::io::RunSummary s;
  s.steps = 10;
  s.closure_error = 1e-9;
  s.energy_scale = 1e-3;
  s.thermal_step_limit = std::numeric_limits<double>::infinity();
  s.walls.push_back({"floor", 0.25, 0.0, 3});
  const auto j = nlohmann::json::parse(tdem::io::summary_json(s));
  for (const char* key :
       {"steps", "time", "dt", "rayleigh_time", "hertz_time", "contacts", "ledger", "closure_error",
        "relative_closure_error", "heat_generated", "walls", "wall_clock", "status"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_DOUBLE_EQ(j["relative_closure_error"].get<double>(), 1e-6);
  EXPECT_EQ(j["walls"][0]["name"], "floor");
  EXPECT_DOUBLE_EQ(j["walls"][0]["heat"].get<double>(), 0.25);
  EXPECT_TRUE(j["thermal_step_limit"].is_null());  // inf is not JSON
}

TEST(IoSnapshot, ColumnsFollowTheDimension) {
  const auto s = tdem::scenario::load_scenario_text(tdem::test::kTinyScenario3D, "t.toml", ".");
  tdem::Simulation<3> sim;
  tdem::scenario::build_simulation<3>(s, tdem::scenario::choose_time_step(s), sim);
  sim.setup();
  const std::string csv = tdem::io::snapshot_csv<3>(sim);
  EXPECT_TRUE(csv.starts_with(
      "id,x,y,z,vx,vy,vz,wx,wy,wz,radius,temperature,heat_rate,material\n0,0,0,0.001,"));
  EXPECT_NE(csv.find(",iron\n1,0.003,"), std::string::npos) << csv;
  EXPECT_EQ(tdem::io::snapshot_header<2>(),
            "id,x,y,vx,vy,w,radius,temperature,heat_rate,material\n");
  EXPECT_EQ(tdem::io::snapshot_name(42), "snapshot_000042.csv");
}

}  // namespace
