// The built `tdem study` end to end on a tiny study (two 30-disk systems, short stages):
// the study folder, every system's run folder, comparison.json with the keys and types the
// plot scripts and docs/HVC_STUDY.md promise, comparison.md, and the exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_scenario_helpers.hpp"
#include "test_study_fixtures.hpp"

namespace {

namespace fs = std::filesystem;
using tdem::test::ScratchDir;

int tdem(const ScratchDir& dir, const std::string& args) {
  const std::string cmd =
      std::string("\"") + TDEM_BINARY + "\" " + args + " >\"" + dir.file("tdem.out") + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string output(const ScratchDir& dir) {
  return tdem::test::read_text(dir.file("tdem.out"));
}

bool have_matplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") == 0;
}

/// A number, or null (a value that could not be measured).
bool number_or_null(const nlohmann::json& j) {
  return j.is_number() || j.is_null();
}

std::string write_study(const ScratchDir& dir) {
  dir.write("base.toml", tdem::test::kStudyBase2D);
  return dir.write("study.toml", std::string("[study]\nname = \"tiny\"\nparallel = 2\n"
                                             "[base]\nscenario = \"base.toml\"\n") +
                                     tdem::test::kStudyVariants);
}

TEST(StudyCommand, TinyStudyWritesTheComparisonAndEveryRunFolder) {
  ScratchDir dir;
  const std::string study = write_study(dir);
  const std::string out = dir.file("study");
  ASSERT_EQ(tdem(dir, "study \"" + study + "\" --out \"" + out + "\" --no-plots"), 0)
      << output(dir);
  const std::string log = output(dir);
  EXPECT_NE(log.find("[A] "), std::string::npos) << log;  // parallel: lines carry the system
  EXPECT_NE(log.find("[B] "), std::string::npos) << log;
  for (const char* f : {"comparison.json", "comparison.md", "study.toml", "study.log"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  for (const char* system : {"A", "B"})
    for (const char* f :
         {"probes.csv", "energy.csv", "summary.json", "particles.pvd", "walls.pvd",
          "snapshot_000000.vtu", "snapshot_000000.csv", "run.log", "scenario.resolved.toml"})
      EXPECT_TRUE(fs::exists(fs::path(out) / system / f)) << system << "/" << f;

  const auto c =
      nlohmann::json::parse(tdem::test::read_text((fs::path(out) / "comparison.json").string()));
  ASSERT_TRUE(c["systems"].is_array());
  ASSERT_EQ(c["systems"].size(), 2u);
  const char* names[] = {"A", "B"};
  for (int k = 0; k < 2; ++k) {
    const auto& s = c["systems"][k];
    EXPECT_EQ(s["name"], names[k]);
    EXPECT_EQ(s["run_dir"], names[k]);
    EXPECT_TRUE(fs::exists(fs::path(out) / s["run_dir"].get<std::string>() / "probes.csv"));
    EXPECT_EQ(s["status"], "completed");
    for (const char* key :
         {"solid_fraction", "coordination", "heat_generated_J", "peak_temperature_K",
          "mean_temperature_rise_K", "mass_kg", "diffusivity_m2_per_s"})
      EXPECT_TRUE(s[key].is_number()) << names[k] << " " << key;
    EXPECT_GT(s["solid_fraction"].get<double>(), 0.3);
    EXPECT_GT(s["peak_temperature_K"].get<double>(), 300.0);
    ASSERT_TRUE(s["probes"].is_array());
    ASSERT_EQ(s["probes"].size(), 2u);
    for (const auto& p : s["probes"]) {
      EXPECT_TRUE(p["name"].is_string());
      ASSERT_TRUE(p["position"].is_array());
      EXPECT_EQ(p["position"].size(), 2u);
      for (const char* key : {"A", "B", "R2", "t_half_s"})
        EXPECT_TRUE(number_or_null(p[key])) << key;
      EXPECT_TRUE(p["t_half_s"].is_number());
    }
  }
  // B packs the same disks: the same mass
  EXPECT_DOUBLE_EQ(c["systems"][0]["mass_kg"].get<double>(),
                   c["systems"][1]["mass_kg"].get<double>());
  const auto& f = c["findings"];
  ASSERT_TRUE(f.is_object());
  EXPECT_TRUE(f["log_law_min_R2"].is_number());
  EXPECT_TRUE(f["A_hotter_than_B"].is_boolean());
  EXPECT_TRUE(f["C_faster_than_A"].is_null());  // no system plays C here
  EXPECT_TRUE(f["definitions"].is_object());

  const std::string md = tdem::test::read_text((fs::path(out) / "comparison.md").string());
  EXPECT_NE(md.find("| solid fraction of the compact |"), std::string::npos) << md;
  EXPECT_NE(md.find("Denser packing, higher temperature?"), std::string::npos) << md;
  EXPECT_NE(md.find("| B | mid |"), std::string::npos) << md;

  // the folder is not overwritten without --force; with it, the study runs again
  EXPECT_EQ(tdem(dir, "study \"" + study + "\" --out \"" + out + "\" --no-plots"), 2)
      << output(dir);
  EXPECT_NE(output(dir).find("--force"), std::string::npos) << output(dir);
  EXPECT_EQ(tdem(dir, "study \"" + study + "\" --out \"" + out + "\" --no-plots --force --jobs 1"),
            0)
      << output(dir);
  EXPECT_EQ(output(dir).find("[A] "), std::string::npos);  // one at a time: no prefixes
}

TEST(StudyCommand, FiguresOfEveryRunAndTheSideBySideOne) {
  if (!have_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks matplotlib or numpy";
  ScratchDir dir;
  const std::string study = write_study(dir);
  const std::string out = dir.file("study");
  ASSERT_EQ(tdem(dir, "study \"" + study + "\" --out \"" + out + "\""), 0) << output(dir);
  EXPECT_TRUE(fs::exists(fs::path(out) / "figures" / "systems_side_by_side.png")) << output(dir);
  for (const char* system : {"A", "B"})
    for (const char* f : {"probe_temperatures.png", "temperature_map.png", "energy.png"})
      EXPECT_TRUE(fs::exists(fs::path(out) / system / "figures" / f)) << system << "/" << f;
}

TEST(StudyCommand, ABadStudyExitsWithTwoAndCreatesNothing) {
  ScratchDir dir;
  dir.write("base.toml", tdem::test::kStudyBase2D);
  const std::string study =
      dir.write("bad.toml",
                "[base]\nscenario = \"base.toml\"\n[[variant]]\nname = \"A\"\n"
                "[[variant.stage]]\nname = \"fil\"\n");
  const std::string out = dir.file("study");
  EXPECT_EQ(tdem(dir, "study \"" + study + "\" --out \"" + out + "\""), 2) << output(dir);
  EXPECT_NE(output(dir).find("bad.toml:6: 'variant.stage.name': the base scenario"),
            std::string::npos)
      << output(dir);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
