// [[stage]] and [[probe]] blocks and their [output] keys: every key parses into StageConfig /
// ProbeConfig, the resolved file loads back the same, and bad stage input is refused with
// file:line and key (docs/INPUT.md, "Stages" and "Probes").
#include <gtest/gtest.h>

#include <string>

#include "tdem/core/error.hpp"
#include "tdem/scenario/scenario_loader.hpp"
#include "tdem/scenario/scenario_writer.hpp"

namespace {

using namespace tdem::scenario;
using tdem::StageKind;

// A valid 2D scene: a floor, a punch above and two disks; stages and probes are appended.
const std::string kScene =
    "[simulation]\ndimension = 2\n"
    "[thermal]\nthermal_expansion = true\n"
    "[[material]]\nname = \"iron\"\nyoungs_modulus = 1e7\n"
    "[[wall]]\nname = \"floor\"\npoint = [0, 0]\nnormal = [0, 1]\nmaterial = \"iron\"\n"
    "[[wall]]\nname = \"punch\"\npoint = [0, 0.01]\nnormal = [0, -1]\nmaterial = \"iron\"\n"
    "[[particles]]\nmaterial = \"iron\"\nradius = 0.001\n"
    "positions = [[0.002, 0.001], [0.005, 0.001]]\n";

const std::string kEveryKey = kScene + R"(
[[stage]]
type = "fill"
name = "pack"
duration = 0.5
check_interval = 2e-4
kinetic_energy_per_particle = 1e-9
mode = "grow"
target_solid_fraction = 0.6
growth_rate = 5.0
measure_box = [0.0, 0.0, 0.01, 0.004]
friction = 0.0
rolling_friction = 0.2

[[stage]]
type = "fill"
quiet_speed = 0.002

[[stage]]
type = "impact"
name = "strike"
duration = 0.01
check_interval = 5e-5
quiet_speed = 0.02
hammer = "punch"
hammer_mass = 0.25
hammer_speed = 8.0
hammer_gap = 1e-4
hold_hammer = true

[[stage]]
type = "run"
duration = 0.002
check_interval = 1e-4

[[stage]]
type = "relax"
name = "cool"
duration = 50.0
solver = "implicit"
first_step = 1e-3
step_growth = 1.2
max_step = 2.0
samples_per_decade = 8
first_sample = 0.01
reequilibrate_threshold = 0.05
reequilibrate_steps = 500

[[stage]]
type = "relax"
duration = 10.0
solver = "explicit"

[[probe]]
name = "low"
point = [0.002, 0.001]

[[probe]]
box_min = [0.0, 0.0]
box_max = [0.01, 0.002]

[output]
probe_interval = 1e-4
fit_window = [0.5, 8.0]
)";

TEST(ScenarioStages, EveryStageKeyIsRead) {
  const Scenario s = load_scenario_text(kEveryKey, "stages.toml", ".");
  const auto& st = s.config.stages;
  ASSERT_TRUE(s.config.stages_given);
  ASSERT_EQ(st.size(), 6u);
  EXPECT_EQ(st[0].kind, StageKind::fill);
  EXPECT_EQ(st[0].name, "pack");
  EXPECT_DOUBLE_EQ(st[0].duration, 0.5);
  EXPECT_DOUBLE_EQ(st[0].check_interval, 2e-4);
  EXPECT_DOUBLE_EQ(st[0].kinetic_energy_per_particle.value(), 1e-9);
  EXPECT_EQ(st[0].fill_mode, tdem::FillMode::grow);
  EXPECT_DOUBLE_EQ(st[0].target_solid_fraction, 0.6);
  EXPECT_DOUBLE_EQ(st[0].growth_rate, 5.0);
  ASSERT_TRUE(st[0].measure_box);
  EXPECT_DOUBLE_EQ((*st[0].measure_box)[1], 0.0);
  EXPECT_DOUBLE_EQ((*st[0].measure_box)[3], 0.01);  // 2D: min (x, y, 0), max (x, y, 0)
  EXPECT_DOUBLE_EQ((*st[0].measure_box)[4], 0.004);
  EXPECT_EQ(st[0].line, 23);  // the [[stage]] header
  EXPECT_LT(st[0].line, st[1].line);
  EXPECT_EQ(st[1].name, "fill");  // the type, when not taken
  EXPECT_EQ(st[1].fill_mode, tdem::FillMode::settle);
  EXPECT_DOUBLE_EQ(st[1].quiet_speed, 0.002);
  EXPECT_DOUBLE_EQ(st[1].duration, 0.0);  // no cap
  EXPECT_EQ(st[2].kind, StageKind::impact);
  EXPECT_EQ(st[2].hammer, "punch");
  EXPECT_DOUBLE_EQ(st[2].hammer_mass, 0.25);
  EXPECT_DOUBLE_EQ(st[2].hammer_speed, 8.0);
  EXPECT_DOUBLE_EQ(st[2].hammer_gap, 1e-4);
  EXPECT_DOUBLE_EQ(st[2].quiet_speed, 0.02);
  EXPECT_TRUE(st[2].hold_hammer);
  ASSERT_EQ(s.config.stage_contact.size(), st.size());
  EXPECT_DOUBLE_EQ(s.config.stage_contact[0].friction.value(), 0.0);
  EXPECT_DOUBLE_EQ(s.config.stage_contact[0].rolling_friction.value(), 0.2);
  EXPECT_FALSE(s.config.stage_contact[1].any());
  EXPECT_FALSE(s.config.stage_contact[2].any());
  EXPECT_EQ(st[3].kind, StageKind::run);
  EXPECT_EQ(st[3].name, "run");
  EXPECT_EQ(st[4].kind, StageKind::relax);
  EXPECT_EQ(st[4].solver, tdem::RelaxSolver::implicit);
  EXPECT_DOUBLE_EQ(st[4].first_step, 1e-3);
  EXPECT_DOUBLE_EQ(st[4].step_growth, 1.2);
  EXPECT_DOUBLE_EQ(st[4].max_step, 2.0);
  EXPECT_DOUBLE_EQ(st[4].samples_per_decade, 8.0);
  EXPECT_DOUBLE_EQ(st[4].first_sample, 0.01);
  EXPECT_DOUBLE_EQ(st[4].reequilibrate_threshold, 0.05);
  EXPECT_EQ(st[4].reequilibrate_steps, 500);
  EXPECT_EQ(st[5].solver, tdem::RelaxSolver::explicit_euler);
  EXPECT_EQ(st[5].name, "relax");
  ASSERT_EQ(s.config.probes.size(), 2u);
  EXPECT_FALSE(s.config.probes[0].box);
  EXPECT_DOUBLE_EQ(s.config.probes[0].point[1], 0.001);
  EXPECT_EQ(s.config.probes[1].name, "probe1");
  EXPECT_TRUE(s.config.probes[1].box);
  EXPECT_DOUBLE_EQ(s.config.probes[1].position()[0], 0.005);
  EXPECT_DOUBLE_EQ(s.config.output.probe_interval, 1e-4);
  ASSERT_TRUE(s.config.output.fit_window);
  EXPECT_DOUBLE_EQ((*s.config.output.fit_window)[1], 8.0);
}

TEST(ScenarioStages, ResolvedFileLoadsBackTheSame) {
  const Scenario a = load_scenario_text(kEveryKey, "stages.toml", ".");
  const std::string text = resolved_scenario_toml(a.config);
  EXPECT_EQ(text.find("duration = 0\n[[stage]]"), std::string::npos);
  const Scenario b = load_scenario_text(text, "resolved.toml", ".");
  EXPECT_EQ(resolved_scenario_toml(b.config), text);
  ASSERT_EQ(b.config.stages.size(), a.config.stages.size());
  EXPECT_EQ(b.config.stages[1].name, "fill");
  EXPECT_EQ(b.config.probes[1].name, "probe1");
  EXPECT_TRUE(b.config.stages[2].hold_hammer);
  EXPECT_DOUBLE_EQ(b.config.stage_contact[0].rolling_friction.value(), 0.2);
  EXPECT_NE(text.find("hold_hammer = true"), std::string::npos);
}

TEST(ScenarioStages, FitOverEachProbesRiseAndRelaxSnapshots) {
  const std::string text = kScene +
                           "[[stage]]\ntype = \"relax\"\nduration = 10\n"
                           "[output]\nfit_window = \"rise\"\nfit_rise_fractions = [0.2, 0.8]\n"
                           "relax_snapshots_per_decade = 2\nvtk = false\n";
  const Scenario a = load_scenario_text(text, "rise.toml", ".");
  EXPECT_TRUE(a.config.output.fit_rise);
  EXPECT_FALSE(a.config.output.fit_window);
  EXPECT_DOUBLE_EQ(a.config.output.fit_rise_fractions[0], 0.2);
  EXPECT_DOUBLE_EQ(a.config.output.fit_rise_fractions[1], 0.8);
  EXPECT_DOUBLE_EQ(a.config.output.relax_snapshots_per_decade, 2.0);
  EXPECT_FALSE(a.config.output.vtk);
  const std::string resolved = resolved_scenario_toml(a.config);
  const Scenario b = load_scenario_text(resolved, "resolved.toml", ".");
  EXPECT_TRUE(b.config.output.fit_rise);
  EXPECT_DOUBLE_EQ(b.config.output.fit_rise_fractions[1], 0.8);
  EXPECT_FALSE(b.config.output.vtk);
  EXPECT_EQ(resolved_scenario_toml(b.config), resolved);
  // defaults: VTK on, one relax snapshot per decade
  const Scenario c = load_scenario_text(kScene + "[[stage]]\ntype = \"relax\"\nduration = 10\n",
                                        "plain.toml", ".");
  EXPECT_TRUE(c.config.output.vtk);
  EXPECT_DOUBLE_EQ(c.config.output.relax_snapshots_per_decade, 1.0);
  EXPECT_FALSE(c.config.output.fit_rise);
}

TEST(ScenarioStages, WithoutStagesOneRunStageOfTheDuration) {
  const std::string text = kScene.substr(0, kScene.find("[thermal]")) + "duration = 0.003\n" +
                           kScene.substr(kScene.find("[thermal]"));
  const Scenario s = load_scenario_text(text, "plain.toml", ".");
  EXPECT_FALSE(s.config.stages_given);
  ASSERT_EQ(s.config.stages.size(), 1u);
  EXPECT_EQ(s.config.stages[0].kind, StageKind::run);
  EXPECT_DOUBLE_EQ(s.config.stages[0].duration, 0.003);
  const std::string resolved = resolved_scenario_toml(s.config);
  EXPECT_NE(resolved.find("duration = 0.003"), std::string::npos);
  EXPECT_EQ(resolved.find("[[stage]]"), std::string::npos);
}

TEST(ScenarioStages, DefaultNamesCountUp) {
  const std::string relax = "[[stage]]\ntype = \"relax\"\nduration = 1\n";
  const Scenario s = load_scenario_text(kScene + relax + relax + relax, "r.toml", ".");
  ASSERT_EQ(s.config.stages.size(), 3u);
  EXPECT_EQ(s.config.stages[0].name, "relax");
  EXPECT_EQ(s.config.stages[1].name, "relax2");
  EXPECT_EQ(s.config.stages[2].name, "relax3");
}

struct BadStage {
  const char* name;
  std::string text;  // appended to kScene; the marker "# <-" is on the expected line
  const char* key;
  const char* substring;
};

void PrintTo(const BadStage& c, std::ostream* os) {
  *os << c.name;
}

std::vector<BadStage> bad_stages() {
  const std::string relax = "[[stage]]\ntype = \"relax\"\nduration = 10\n";
  return {
      {"UnknownType", "[[stage]]\ntype = \"squash\"  # <-\n", "stage.type",
       "expected one of \"fill\", \"impact\", \"relax\", \"run\""},
      {"MissingType", "[[stage]]  # <-\nduration = 1\n", "stage.type", "is required"},
      {"HammerIsNoWall",
       "[[stage]]\ntype = \"impact\"\nhammer = \"anvil\"  # <-\nhammer_mass = 1\n"
       "hammer_speed = 1\n",
       "stage.hammer", "no wall is named \"anvil\"; defined walls: floor, punch"},
      {"HammerMassMissing",
       "[[stage]]  # <-\ntype = \"impact\"\nhammer = \"punch\"\nhammer_speed = 1\n",
       "stage.hammer_mass", "is required"},
      {"NegativeDuration", "[[stage]]\ntype = \"relax\"\nduration = -1  # <-\n", "stage.duration",
       "-1 is out of range; expected duration > 0"},
      {"NegativeCap", "[[stage]]\ntype = \"fill\"\nduration = -0.1  # <-\n", "stage.duration",
       "expected duration >= 0"},
      {"RunWithoutDuration", "[[stage]]  # <-\ntype = \"run\"\n", "stage.duration", "is required"},
      {"FractionAboveOne",
       "[[stage]]\ntype = \"fill\"\nmode = \"grow\"\ntarget_solid_fraction = 1.2  # <-\n",
       "stage.target_solid_fraction", "expected 0 < fraction < 1"},
      {"FractionZero",
       "[[stage]]\ntype = \"fill\"\nmode = \"grow\"\ntarget_solid_fraction = 0  # <-\n",
       "stage.target_solid_fraction", "expected 0 < fraction < 1"},
      {"FractionWithSettle", "[[stage]]\ntype = \"fill\"\ntarget_solid_fraction = 0.5  # <-\n",
       "stage.target_solid_fraction", "only used with mode = \"grow\""},
      {"KeyOfAnotherType", "[[stage]]\ntype = \"fill\"\nhammer = \"punch\"  # <-\n", "stage.hammer",
       "only used in stages of type \"impact\", not \"fill\""},
      {"QuietInRelax", relax + "quiet_speed = 0.1  # <-\n", "stage.quiet_speed",
       "only used in stages of type \"fill\" or \"impact\""},
      {"MeasureBoxLength", "[[stage]]\ntype = \"fill\"\nmeasure_box = [0, 0, 1]  # <-\n",
       "stage.measure_box", "expected 4 numbers"},
      {"DuplicateName",
       relax + "[[stage]]\ntype = \"relax\"\nname = \"relax\"  # <-\nduration = 1\n", "stage.name",
       "already defined at line"},
      {"ExplicitWithGrowth", relax + "solver = \"explicit\"\nstep_growth = 1.5  # <-\n",
       "stage.step_growth", "only used with solver = \"implicit\""},
      {"FirstSampleAfterEnd", relax + "first_sample = 20  # <-\n", "stage.first_sample",
       "expected first_sample < duration"},
      {"BothQuietKeys",
       "[[stage]]\ntype = \"fill\"\nquiet_speed = 0.1  # <-\nkinetic_energy_per_particle = 1\n",
       "stage.quiet_speed", "not both"},
      {"DurationBesideStages", "[simulation]\nduration = 1  # <-\n", "simulation.duration",
       "is not used when the scenario has [[stage]] blocks"},
      {"ProbePointAndBox",
       relax + "[[probe]]\npoint = [0, 0]  # <-\nbox_min = [0, 0]\nbox_max = [1, 1]\n",
       "probe.point", "not both"},
      {"ProbeWithoutPlace", relax + "[[probe]]  # <-\nname = \"p\"\n", "probe.point",
       "is required"},
      {"ProbeBoxInverted", relax + "[[probe]]\nbox_min = [0, 1]\nbox_max = [1, 0]  # <-\n",
       "probe.box_max", "must exceed box_min"},
      {"FitWindowAfterRelax", relax + "[output]\nfit_window = [20, 30]  # <-\n",
       "output.fit_window", "the last relax stage (\"relax\", line"},
      {"FitWindowReversed", relax + "[output]\nfit_window = [2, 1]  # <-\n", "output.fit_window",
       "expected t0 < t1"},
      {"FitWindowWord", relax + "[output]\nfit_window = \"peak\"  # <-\n", "output.fit_window",
       "expected one of \"rise\""},
      {"RiseFractionsWithoutRise", relax + "[output]\nfit_rise_fractions = [0.1, 0.9]  # <-\n",
       "output.fit_rise_fractions", "only used with fit_window = \"rise\""},
      {"RiseFractionsReversed",
       relax + "[output]\nfit_window = \"rise\"\nfit_rise_fractions = [0.9, 0.1]  # <-\n",
       "output.fit_rise_fractions", "0 < lo < hi < 1"},
      {"FrictionInImpact",
       "[[stage]]\ntype = \"impact\"\nhammer = \"punch\"\nhammer_mass = 1\nhammer_speed = 1\n"
       "friction = 0.1  # <-\n",
       "stage.friction", "only used in stages of type \"fill\", not \"impact\""},
      {"HoldInFill", "[[stage]]\ntype = \"fill\"\nhold_hammer = true  # <-\n",
       "stage.hold_hammer", "only used in stages of type \"impact\", not \"fill\""},
      {"HoldNotBool",
       "[[stage]]\ntype = \"impact\"\nhammer = \"punch\"\nhammer_mass = 1\nhammer_speed = 1\n"
       "hold_hammer = 1  # <-\n",
       "stage.hold_hammer", "expected true or false"},
      {"NegativeFillFriction", "[[stage]]\ntype = \"fill\"\nfriction = -0.5  # <-\n",
       "stage.friction", "expected mu >= 0"},
  };
}

int marker_line(const std::string& text) {
  const auto pos = text.find("# <-");
  int line = 1;
  for (std::size_t k = 0; k < pos; ++k) line += text[k] == '\n';
  return line;
}

class ScenarioStageErrors : public ::testing::TestWithParam<BadStage> {};

TEST_P(ScenarioStageErrors, NameLineAndKey) {
  const BadStage& c = GetParam();
  std::string text = kScene + c.text;
  if (c.text.starts_with("[simulation]")) {  // a second [simulation] key: merge it
    text = "[simulation]\ndimension = 2\nduration = 1  # <-\n" +
           kScene.substr(kScene.find("[thermal]")) + "[[stage]]\ntype = \"run\"\nduration = 1\n";
  }
  const int line = marker_line(text);
  try {
    load_scenario_text(text, "bad.toml", ".");
    FAIL() << "accepted: " << c.name;
  } catch (const tdem::InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.line(), line) << msg;
    EXPECT_EQ(e.key(), c.key) << msg;
    EXPECT_NE(msg.find("bad.toml:" + std::to_string(line) + ": '" + c.key + "': "),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find(c.substring), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(Stages, ScenarioStageErrors, ::testing::ValuesIn(bad_stages()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ScenarioStages, CylinderHammerIsRefused) {
  const std::string text =
      "[simulation]\ndimension = 3\n[[material]]\nname = \"iron\"\nyoungs_modulus = 1e7\n"
      "[[wall]]\nname = \"die\"\ntype = \"cylinder\"\npoint = [0, 0, 0]\naxis = [0, 0, 1]\n"
      "radius = 0.01\nmaterial = \"iron\"\n"
      "[[particles]]\nmaterial = \"iron\"\nradius = 0.001\npositions = [[0, 0, 0.001]]\n"
      "[[stage]]\ntype = \"impact\"\nhammer = \"die\"\nhammer_mass = 1\nhammer_speed = 1\n";
  try {
    load_scenario_text(text, "cyl.toml", ".");
    FAIL() << "accepted a cylinder hammer";
  } catch (const tdem::InputError& e) {
    EXPECT_EQ(e.key(), "stage.hammer");
    EXPECT_EQ(e.line(), 19);
    EXPECT_NE(std::string(e.what()).find("is a cylinder; the hammer must be a plane"),
              std::string::npos)
        << e.what();
  }
}

TEST(ScenarioStages, RelaxNeedsThermal) {
  std::string text = kScene + "[[stage]]\ntype = \"relax\"\nduration = 1\n";
  text.replace(text.find("thermal_expansion = true"), 24, "enabled = false");
  EXPECT_THROW(load_scenario_text(text, "cold.toml", "."), tdem::InputError);
}

TEST(ScenarioStages, ReequilibrationNeedsThermalExpansion) {
  std::string text = kScene +
                     "[[stage]]\ntype = \"relax\"\nduration = 1\n"
                     "reequilibrate_threshold = 0.1\n";
  text.replace(text.find("thermal_expansion = true"), 24, "thermal_expansion = false");
  try {
    load_scenario_text(text, "t.toml", ".");
    FAIL();
  } catch (const tdem::InputError& e) {
    EXPECT_EQ(e.key(), "stage.reequilibrate_threshold");
  }
}

}  // namespace
