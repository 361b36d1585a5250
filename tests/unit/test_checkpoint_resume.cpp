// Checkpoints and --resume (docs/RELIABILITY.md): a run stopped in a coupled stage or in
// a relaxation stage, or left with a periodic checkpoint, continues to bitwise the same
// outputs as an uninterrupted run; damaged checkpoints are refused; a checkpoint that cannot
// be written stops the run with exit 4 and leaves the last good one as it was.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "tdem/core/error.hpp"
#include "tdem/io/checkpoint_file.hpp"
#include "tdem/scenario/scenario_loader.hpp"
#include "tdem/study/scenario_run.hpp"
#include "test_scenario_helpers.hpp"
#include "test_study_fixtures.hpp"

namespace {

namespace fs = std::filesystem;
using tdem::test::read_text;
using tdem::test::ScratchDir;

/// The study fixture (fill, held blow, relaxation) with periodic checkpoints.
std::string scenario_text(long every_steps = 0, long every_samples = 0) {
  std::string text = tdem::test::kStudyBase2D;
  text.replace(
      text.find("[output]\n"), 9,
      "[output]\ncheckpoint_interval = 0\ncheckpoint_steps = " + std::to_string(every_steps) +
          "\ncheckpoint_samples = " + std::to_string(every_samples) + "\n");
  return text;
}

/// Runs the scenario into out; stop_after > 0 stops it at that many stop polls (one per
/// coupled step, one per relax sample). resume: a checkpoint payload to continue.
tdem::study::RunResult run(const std::string& text, const std::string& out, long stop_after = 0,
                           const std::string& resume = {}) {
  const auto sc = tdem::scenario::load_scenario_text(text, "ck.toml", ".");
  tdem::study::RunOptions opt;
  opt.out = out;
  opt.quiet = true;
  opt.threads = 1;
  opt.checkpoints = true;
  opt.resume = resume;
  auto polls = std::make_shared<long>(0);
  if (stop_after > 0) opt.stop = [polls, stop_after] { return ++*polls > stop_after; };
  return tdem::study::run_scenario(sc, opt);
}

std::string checkpoint_payload(const std::string& dir) {
  int dimension = 0;
  std::string payload = tdem::io::read_checkpoint_file(fs::path(dir) / "checkpoint.bin", dimension);
  EXPECT_EQ(dimension, 2);
  return payload;
}

/// summary.json without its wall-clock fields (the one thing a resumed run may differ in).
std::string summary_without_clock(const std::string& dir) {
  const std::string text = read_text((fs::path(dir) / "summary.json").string());
  return std::regex_replace(text, std::regex(R"("(wall|loop)_clock": [^,\n]*)"), "\"$1_clock\": x");
}

/// Every output but run.log (which records wall-clock times and the resume) is the same;
/// scenario.resolved.toml is left out too (the runs compared differ in their checkpoint
/// settings).
void expect_same_outputs(const std::string& a, const std::string& b) {
  long compared = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    const std::string name = e.path().filename().string();
    if (name == "run.log" || name == "summary.json" || name == "checkpoint.bin" ||
        name == "scenario.resolved.toml" || name.starts_with("."))
      continue;
    ASSERT_TRUE(fs::exists(fs::path(b) / name)) << name;
    EXPECT_TRUE(read_text(e.path().string()) == read_text((fs::path(b) / name).string()))
        << name << " differs";
    ++compared;
  }
  EXPECT_GT(compared, 10);
  EXPECT_EQ(summary_without_clock(a), summary_without_clock(b));
}

/// Steps of each coupled stage of the uninterrupted run.
std::vector<long> stage_steps(const std::string& dir) {
  const auto s = nlohmann::json::parse(read_text((fs::path(dir) / "summary.json").string()));
  std::vector<long> steps;
  for (const auto& st : s["stages"]) steps.push_back(st["steps"].get<long>());
  return steps;
}

class Resume : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    s_dir = std::make_unique<ScratchDir>();
    s_reference = s_dir->file("uninterrupted");
    ASSERT_EQ(run(scenario_text(), s_reference).exit_code, tdem::kExitOk);
    s_steps = stage_steps(s_reference);
    ASSERT_EQ(s_steps.size(), 3u);
    ASSERT_GT(s_steps[0], 200);  // fill
    ASSERT_GT(s_steps[1], 50);   // blow
  }
  static void TearDownTestSuite() { s_dir.reset(); }

  /// Stops after `polls`, checks the stop's checkpoint and outputs, resumes, compares.
  void stop_and_resume(long polls, const std::string& name) {
    const std::string out = s_dir->file(name);
    const auto stopped = run(scenario_text(), out, polls);
    ASSERT_EQ(stopped.exit_code, tdem::kExitInterrupted);
    EXPECT_EQ(stopped.summary.status, "interrupted");
    ASSERT_TRUE(fs::exists(fs::path(out) / "checkpoint.bin"));
    const auto resumed = run(scenario_text(), out, 0, checkpoint_payload(out));
    ASSERT_EQ(resumed.exit_code, tdem::kExitOk);
    expect_same_outputs(s_reference, out);
  }

  static inline std::unique_ptr<ScratchDir> s_dir;
  static inline std::string s_reference;
  static inline std::vector<long> s_steps;
};

TEST_F(Resume, StoppedInTheFillContinuesBitForBit) {
  stop_and_resume(s_steps[0] / 2, "fill");
}

TEST_F(Resume, StoppedInTheBlowContinuesBitForBit) {
  stop_and_resume(s_steps[0] + s_steps[1] / 3, "blow");
}

TEST_F(Resume, StoppedInTheRelaxationContinuesBitForBit) {
  // the relaxation polls once per probe sample
  stop_and_resume(s_steps[0] + s_steps[1] + 9, "relax");
}

TEST_F(Resume, PeriodicCheckpointOfAFinishedRunContinuesBitForBit) {
  // a run that checkpoints every 300 steps and every 5 samples; its last checkpoint is late
  // in the relaxation. A copy of the folder resumed from it ends with the same outputs.
  const std::string out = s_dir->file("periodic");
  ASSERT_EQ(run(scenario_text(300, 5), out).exit_code, tdem::kExitOk);
  expect_same_outputs(s_reference, out);
  const std::string copy = s_dir->file("periodic_copy");
  fs::copy(out, copy);
  ASSERT_EQ(run(scenario_text(300, 5), copy, 0, checkpoint_payload(copy)).exit_code, tdem::kExitOk);
  expect_same_outputs(s_reference, copy);
  // and a checkpoint from the coupled part: stop late in the blow with periodic ones on
  const std::string mid = s_dir->file("periodic_mid");
  ASSERT_EQ(run(scenario_text(300, 5), mid, s_steps[0] + s_steps[1] - 5).exit_code,
            tdem::kExitInterrupted);
  ASSERT_EQ(run(scenario_text(300, 5), mid, 0, checkpoint_payload(mid)).exit_code, tdem::kExitOk);
  expect_same_outputs(s_reference, mid);
}

// The same fixture on the hysteretic law: its own history column (delta_max) goes into the
// checkpoint and comes back; stopped in the blow, the run continues bit for bit.
TEST(ResumeHysteretic, StoppedInTheBlowContinuesBitForBit) {
  std::string text = scenario_text();
  const std::string hertz = "youngs_modulus = 1e7\nrestitution = 0.3\n";
  ASSERT_NE(text.find(hertz), std::string::npos);
  text.replace(text.find(hertz), hertz.size(),
               "youngs_modulus = 1e7\ncontact_law = \"hooke_hysteresis\"\n"
               "loading_stiffness = 2000\nunloading_stiffness = 8000\n");
  ScratchDir dir;
  const std::string reference = dir.file("uninterrupted"), out = dir.file("stopped");
  ASSERT_EQ(run(text, reference).exit_code, tdem::kExitOk);
  const auto steps = stage_steps(reference);
  ASSERT_EQ(steps.size(), 3u);
  const auto summary =
      nlohmann::json::parse(read_text((fs::path(reference) / "summary.json").string()));
  EXPECT_GT(summary["ledger"]["plastic_heat"].get<double>(), 0.0);
  ASSERT_EQ(run(text, out, steps[0] + steps[1] / 2).exit_code, tdem::kExitInterrupted);
  ASSERT_EQ(run(text, out, 0, checkpoint_payload(out)).exit_code, tdem::kExitOk);
  expect_same_outputs(reference, out);
}

TEST_F(Resume, DamagedCheckpointsAreRefusedWithAClearMessage) {
  const std::string out = s_dir->file("damaged");
  ASSERT_EQ(run(scenario_text(), out, 100).exit_code, tdem::kExitInterrupted);
  const fs::path file = fs::path(out) / "checkpoint.bin";
  const std::string good = read_text(file.string());
  auto expect_refused = [&](const std::string& bytes, const std::string& words) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
    int dimension = 0;
    try {
      tdem::io::read_checkpoint_file(file, dimension);
      ADD_FAILURE() << "accepted: " << words;
    } catch (const tdem::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      EXPECT_EQ(e.key(), "--resume");
    }
  };
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x40;
  expect_refused(flipped, "checksum does not match");
  expect_refused(good.substr(0, good.size() - 100), "truncated or damaged");
  expect_refused("not a checkpoint at all", "not a tdem checkpoint");
  expect_refused(std::string(), "not a tdem checkpoint");
  std::string version = good;
  version[8] = 99;  // the format version follows the 8 magic bytes
  expect_refused(version, "format version 99");
  // a checkpoint of the previous format (before the walls' data per candidate slot)
  const std::uint32_t previous = tdem::io::kCheckpointVersion - 1;
  version[8] = static_cast<char>(previous);
  expect_refused(version, "format version " + std::to_string(previous) +
                              ", this tdem reads version " +
                              std::to_string(tdem::io::kCheckpointVersion));
}

TEST_F(Resume, AFailedCheckpointWriteStopsWithFourAndKeepsTheLastGoodOne) {
  const std::string out = s_dir->file("full");
  ASSERT_EQ(run(scenario_text(300, 5), out, s_steps[0] / 2).exit_code, tdem::kExitInterrupted);
  const std::string good = read_text((fs::path(out) / "checkpoint.bin").string());
  // a folder where the temporary file must go makes every checkpoint write fail (as a full
  // disk or a lost permission would)
  fs::create_directory(fs::path(out) / ".checkpoint.bin.tmp");
  const auto failed = run(scenario_text(300, 5), out, 0, checkpoint_payload(out));
  EXPECT_EQ(failed.exit_code, tdem::kExitOutputError);
  EXPECT_EQ(failed.summary.status, "output_error");
  EXPECT_NE(failed.summary.message.find("checkpoint.bin"), std::string::npos)
      << failed.summary.message;
  EXPECT_NE(failed.summary.message.find("the earlier checkpoint.bin is kept"), std::string::npos)
      << failed.summary.message;
  EXPECT_EQ(read_text((fs::path(out) / "checkpoint.bin").string()), good);
  // with room again the same checkpoint still resumes to the uninterrupted result
  fs::remove(fs::path(out) / ".checkpoint.bin.tmp");
  ASSERT_EQ(run(scenario_text(300, 5), out, 0, checkpoint_payload(out)).exit_code, tdem::kExitOk);
  expect_same_outputs(s_reference, out);
}

/// `tdem ARGS` (the built tool), output into DIR/tdem.out; returns the exit code.
int tdem(const ScratchDir& dir, const std::string& args) {
  const std::string cmd =
      std::string("\"") + TDEM_BINARY + "\" " + args + " >\"" + dir.file("tdem.out") + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ResumeCommand, ContinuesFromTheFolderAndRefusesAChangedScenario) {
  ScratchDir dir;
  const std::string scenario = dir.write("ck.toml", scenario_text(400, 4));
  const std::string out = dir.file("run");
  ASSERT_EQ(tdem(dir, "run \"" + scenario + "\" --out \"" + out + "\" --no-plots"), 0)
      << read_text(dir.file("tdem.out"));
  ASSERT_TRUE(fs::exists(fs::path(out) / "checkpoint.bin"));
  const std::string probes = read_text((fs::path(out) / "probes.csv").string());
  // resumed as it stands: the same probe series
  EXPECT_EQ(tdem(dir, "run --resume \"" + out + "\" --no-plots"), 0)
      << read_text(dir.file("tdem.out"));
  EXPECT_NE(read_text(dir.file("tdem.out")).find("resumed from"), std::string::npos);
  EXPECT_EQ(read_text((fs::path(out) / "probes.csv").string()), probes);
  // --resume takes no scenario or --out of its own
  EXPECT_EQ(tdem(dir, "run \"" + scenario + "\" --resume \"" + out + "\""), 2);
  EXPECT_NE(read_text(dir.file("tdem.out")).find("'--resume'"), std::string::npos);
  // a changed scenario is refused: the checkpoint belongs to the old one
  dir.write("ck.toml", scenario_text(400, 4) + "\n# edited\n");
  EXPECT_EQ(tdem(dir, "run --resume \"" + out + "\""), 2);
  EXPECT_NE(read_text(dir.file("tdem.out")).find("has changed"), std::string::npos)
      << read_text(dir.file("tdem.out"));
  // no checkpoint at all
  fs::create_directory(dir.file("empty"));
  EXPECT_EQ(tdem(dir, "run --resume \"" + dir.file("empty") + "\""), 2);
  EXPECT_NE(read_text(dir.file("tdem.out")).find("no checkpoint here"), std::string::npos);
}

/// Ctrl-C in the middle of the default run: exit 130 with a checkpoint and the outputs;
/// --resume then ends with the probe series of an uninterrupted run.
TEST(ResumeCommand, SigintWritesACheckpointAndTheRunContinuesBitForBit) {
  ScratchDir dir;
  const std::string whole = dir.file("whole");
  ASSERT_EQ(tdem(dir, "run --out \"" + whole + "\" --no-plots"), 0);
  const std::string out = dir.file("stopped");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string log = dir.file("stopped.out");
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    execl(TDEM_BINARY, TDEM_BINARY, "run", "--out", out.c_str(), "--no-plots",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // wait until the run is under way (its first outputs exist), then interrupt it
  for (int k = 0; k < 600 && !fs::exists(fs::path(out) / "energy.csv"); ++k) usleep(50000);
  usleep(1000000);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 130) << read_text(dir.file("stopped.out"));
  ASSERT_TRUE(fs::exists(fs::path(out) / "checkpoint.bin"));
  const auto summary = nlohmann::json::parse(read_text((fs::path(out) / "summary.json").string()));
  EXPECT_EQ(summary["status"], "interrupted");
  EXPECT_NE(read_text(dir.file("stopped.out")).find("--resume"), std::string::npos);
  ASSERT_EQ(tdem(dir, "run --resume \"" + out + "\" --no-plots"), 0)
      << read_text(dir.file("tdem.out"));
  EXPECT_EQ(read_text((fs::path(out) / "probes.csv").string()),
            read_text((fs::path(whole) / "probes.csv").string()));
  EXPECT_EQ(read_text((fs::path(out) / "energy.csv").string()),
            read_text((fs::path(whole) / "energy.csv").string()));
  EXPECT_EQ(summary_without_clock(out), summary_without_clock(whole));
}

/// A sphere shot at a soft floor at 30 m/s with the time step chosen for impacts at 1 m/s:
/// the health check stops the run with exit 3, the diagnosis (particle, place, step,
/// likely cause: the time step for that speed) on the screen and in summary.json, and the
/// state at the trouble in checkpoint.trouble.bin.
TEST(HealthCheckRun, UnderResolvedImpactStopsWithThreeAndADiagnosis) {
  ScratchDir dir;
  std::string text = tdem::test::kTinyScenario3D;
  text.replace(text.find("positions"), 9, "velocity = [0, 0, -30]\npositions");
  const std::string out = dir.file("run");
  ASSERT_EQ(
      tdem(dir, "run \"" + dir.write("soft.toml", text) + "\" --out \"" + out + "\" --no-plots"), 3)
      << read_text(dir.file("tdem.out"));
  const std::string screen = read_text(dir.file("tdem.out"));
  for (const char* words : {"numerical trouble at step", "particle id", "floor",
                            "likely cause: time step too large for v", "checkpoint.trouble.bin"})
    EXPECT_NE(screen.find(words), std::string::npos) << words << "\n" << screen;
  const auto summary = nlohmann::json::parse(read_text((fs::path(out) / "summary.json").string()));
  EXPECT_EQ(summary["status"], "numerical_error");
  EXPECT_NE(summary["message"].get<std::string>().find("overlap"), std::string::npos);
  EXPECT_TRUE(fs::exists(fs::path(out) / "checkpoint.trouble.bin"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "energy.csv"));
}

}  // namespace
