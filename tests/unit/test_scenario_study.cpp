// Study files (docs/INPUT.md, "Studies"): the base scenario and its [[variant]] overrides
// parse into complete scenarios, the embedded default study is the paper's three systems,
// and bad variants are refused with the file, line and key of the mistake.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "tdem/core/error.hpp"
#include "tdem/scenario/scenario_writer.hpp"
#include "tdem/study/study_config.hpp"
#include "test_scenario_helpers.hpp"
#include "test_study_fixtures.hpp"

namespace {

using tdem::test::ScratchDir;
using namespace tdem::study;

double sum_r2(const tdem::scenario::Scenario& s) {
  double sum = 0.0;
  for (const auto& p : s.particles) sum += p.radius * p.radius;
  return sum;
}

TEST(Study, InlineBaseAndOverridesMakeCompleteScenarios) {
  const std::string text = "[study]\nname = \"tiny\"\nparallel = 2\n" +
                           tdem::test::inline_base(tdem::test::kStudyBase2D) +
                           tdem::test::kStudyVariants + R"(
[[variant]]
name = "C"
label = "small uniform"
[variant.simulation]
seed = 9
[[variant.particles]]
unset = ["radius_min", "radius_max"]
radius = 0.0003
count = 50
[[variant.probe]]
name = "mid"
replace = true
point = [0.003, 0.003]
)";
  const StudyConfig s = load_study_text(text, "tiny.toml", ".");
  EXPECT_EQ(s.name, "tiny");
  EXPECT_EQ(s.parallel, 2);
  EXPECT_EQ(s.base, "inline");
  ASSERT_EQ(s.variants.size(), 3u);
  const VariantConfig& a = s.variants[0];
  const VariantConfig& b = s.variants[1];
  const VariantConfig& c = s.variants[2];
  EXPECT_EQ(a.name, "A");
  EXPECT_EQ(a.role, "A");  // the name, when it is A, B or C
  EXPECT_EQ(b.label, "rough fill");
  EXPECT_EQ(c.role, "C");
  EXPECT_EQ(s.by_role("B"), &s.variants[1]);
  // A is the base as it is
  EXPECT_EQ(a.scenario.particles.size(), 30u);
  EXPECT_FALSE(a.scenario.config.stage_contact[0].any());
  EXPECT_TRUE(a.scenario.config.stages[1].hold_hammer);
  // B: the same disks, a rough fill; nothing else changed
  ASSERT_EQ(b.scenario.particles.size(), 30u);
  for (std::size_t i = 0; i < 30; ++i)
    EXPECT_EQ(b.scenario.particles[i].radius, a.scenario.particles[i].radius);
  EXPECT_DOUBLE_EQ(b.scenario.config.stage_contact[0].friction.value(), 1.0);
  EXPECT_DOUBLE_EQ(b.scenario.config.stage_contact[0].rolling_friction.value(), 0.2);
  EXPECT_EQ(b.scenario.config.stages[0].quiet_speed, a.scenario.config.stages[0].quiet_speed);
  EXPECT_EQ(tdem::scenario::resolved_scenario_toml(a.scenario.config).find("friction = 1\n"),
            std::string::npos);
  // C: new particles, a new seed, a probe replaced by a point probe
  EXPECT_EQ(c.scenario.config.simulation.seed, 9u);
  ASSERT_EQ(c.scenario.particles.size(), 50u);
  for (const auto& p : c.scenario.particles) EXPECT_DOUBLE_EQ(p.radius, 0.0003);
  ASSERT_EQ(c.scenario.config.probes.size(), 2u);
  EXPECT_FALSE(c.scenario.config.probes[1].box);
  EXPECT_DOUBLE_EQ(c.scenario.config.probes[1].point[1], 0.003);
  EXPECT_TRUE(c.scenario.config.probes[0].box);
}

TEST(Study, TheDefaultStudyIsThePapersThreeSystems) {
  const StudyConfig s = load_study_text(default_study_toml(), std::string(kDefaultStudyName), ".");
  ASSERT_EQ(s.variants.size(), 3u);
  const VariantConfig* a = s.by_role("A");
  const VariantConfig* b = s.by_role("B");
  const VariantConfig* c = s.by_role("C");
  ASSERT_TRUE(a && b && c);
  // A: dense polydisperse, settled without friction
  EXPECT_EQ(a->scenario.particles.size(), 800u);
  EXPECT_DOUBLE_EQ(a->scenario.config.stage_contact[0].friction.value(), 0.0);
  // B: the same particles (same radii, so the same mass), a rough fill; the blow and the
  // powder as in A
  ASSERT_EQ(b->scenario.particles.size(), a->scenario.particles.size());
  for (std::size_t i = 0; i < a->scenario.particles.size(); ++i)
    ASSERT_EQ(b->scenario.particles[i].radius, a->scenario.particles[i].radius);
  EXPECT_GT(b->scenario.config.stage_contact[0].friction.value(), 0.5);
  EXPECT_GT(b->scenario.config.stage_contact[0].rolling_friction.value(), 0.0);
  for (const VariantConfig* v : {a, b, c}) {
    const auto& cfg = v->scenario.config;
    EXPECT_EQ(cfg.materials[0].friction, a->scenario.config.materials[0].friction);
    EXPECT_EQ(cfg.stages[1].hammer_mass, a->scenario.config.stages[1].hammer_mass);
    EXPECT_EQ(cfg.stages[1].hammer_speed, 10.0);
    EXPECT_TRUE(cfg.stages[1].hold_hammer);
    EXPECT_EQ(cfg.probes.size(), 4u);
  }
  // C: smaller uniform particles of the same total mass (disks: mass ~ sum R^2)
  const double rc = c->scenario.particles.front().radius;
  for (const auto& p : c->scenario.particles) EXPECT_EQ(p.radius, rc);
  EXPECT_LT(rc, 0.0004);
  EXPECT_NEAR(sum_r2(c->scenario) / sum_r2(a->scenario), 1.0, 5e-4);
  EXPECT_EQ(c->scenario.config.stage_contact[0].friction,
            a->scenario.config.stage_contact[0].friction);
}

TEST(Study, BaseFromAFileAndItsMistakesCiteThatFile) {
  ScratchDir dir;
  dir.write("base.toml", tdem::test::kStudyBase2D);
  const std::string head = "[base]\nscenario = \"base.toml\"\n";
  const StudyConfig s =
      load_study_text(head + tdem::test::kStudyVariants, "study.toml", dir.path().string());
  EXPECT_EQ(s.name, "study");
  EXPECT_EQ(s.variants.size(), 2u);
  EXPECT_NE(s.base.find("base.toml"), std::string::npos);
  // a mistake in the base file is reported at its line there
  std::string bad = tdem::test::kStudyBase2D;
  bad.replace(bad.find("restitution = 0.3"), 17, "restitution = 3.0");
  dir.write("bad_base.toml", bad);
  try {
    load_study_text(
        "[base]\nscenario = \"bad_base.toml\"\n" + std::string(tdem::test::kStudyVariants),
        "study.toml", dir.path().string());
    FAIL() << "accepted a bad base";
  } catch (const tdem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_base.toml:14: 'material.restitution'"),
              std::string::npos)
        << e.what();
  }
  // a mistake in a variant is reported at its line in the study file
  try {
    load_study_text(head +
                        "[[variant]]\nname = \"B\"\n[[variant.stage]]\nname = \"blow\"\n"
                        "hammer_speed = -2\n",
                    "study.toml", dir.path().string());
    FAIL() << "accepted a bad override";
  } catch (const tdem::InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.line(), 7) << msg;
    EXPECT_EQ(e.key(), "stage.hammer_speed") << msg;
    EXPECT_NE(msg.find("study.toml:7: 'stage.hammer_speed': -2 is out of range"), std::string::npos)
        << msg;
    EXPECT_NE(msg.find("(variant \"B\")"), std::string::npos) << msg;
  }
}

struct BadStudy {
  const char* name;
  std::string text;  // after the [base] of base.toml; "# <-" marks the expected line
  const char* key;
  const char* substring;
};

void PrintTo(const BadStudy& c, std::ostream* os) {
  *os << c.name;
}

std::vector<BadStudy> bad_studies() {
  const std::string a = "[[variant]]\nname = \"A\"\n";
  return {
      {"MissingName", "[[variant]]  # <-\nlabel = \"x\"\n", "variant.name", "is required"},
      {"DuplicateName", a + "[[variant]]\nname = \"A\"  # <-\n", "variant.name",
       "already defined at line 3"},
      {"NameNotPlain", "[[variant]]\nname = \"a b\"  # <-\n", "variant.name",
       "may only contain letters"},
      {"UnknownSection", a + "[variant.simulaton]  # <-\nseed = 2\n", "variant.simulaton",
       "unknown key in [variant]"},
      {"SectionOfTheWrongKind", a + "[variant.stage]  # <-\nname = \"fill\"\n", "variant.stage",
       "expected an array of tables"},
      {"StageNotInBase", a + "[[variant.stage]]\nname = \"squash\"  # <-\n", "variant.stage.name",
       "has no [[stage]] named \"squash\"; it has \"fill\", \"blow\", \"relax\""},
      {"StageWithoutName", a + "[[variant.stage]]  # <-\nfriction = 0.0\n", "variant.stage.name",
       "is required: the name of the base's [[stage]]"},
      {"StageTwice",
       a + "[[variant.stage]]\nname = \"fill\"\n[[variant.stage]]\nname = \"fill\"  # <-\n",
       "variant.stage.name", "already changed by this variant at line 5"},
      {"OverrideOutOfRange", a + "[[variant.stage]]\nname = \"fill\"\nfriction = -1  # <-\n",
       "stage.friction", "(variant \"A\")"},
      {"OverrideOfAnotherStageType",
       a + "[[variant.stage]]\nname = \"fill\"\nhold_hammer = true  # <-\n", "stage.hold_hammer",
       "only used in stages of type \"impact\""},
      {"OverrideUnknownKey", a + "[variant.simulation]\nseeed = 3  # <-\n", "simulation.seeed",
       "unknown key in [simulation]"},
      {"UnsetMissingKey", a + "[[variant.particles]]\nunset = [\"radius\"]  # <-\n",
       "variant.particles.unset", "\"radius\" is not set in the base"},
      {"UnsetAndSet", a + "[[variant.particles]]\nunset = [\"count\"]  # <-\ncount = 3\n",
       "variant.particles.unset", "both unset and set"},
      {"ReplaceAndUnset", a + "[variant.output]\nreplace = true\nunset = [\"fit_window\"]  # <-\n",
       "variant.output.unset", "not used with replace = true"},
      {"TooManyBlocks",
       a + "[[variant.particles]]\ncount = 20\n[[variant.particles]]  # <-\ncount = 5\n",
       "variant.particles", "cannot add one"},
      {"RoleUnknown", "[[variant]]\nname = \"x\"\nrole = \"D\"  # <-\n", "variant.role",
       "expected one of \"A\", \"B\", \"C\""},
      {"RoleTwice", a + "[[variant]]\nname = \"y\"\nrole = \"A\"  # <-\n", "variant.role",
       "already played by variant \"A\""},
      {"NoVariants", "[study]  # <-\nname = \"x\"\n", "variant", "no variants"},
      {"StudyUnknownKey", "[study]\nparalel = 2  # <-\n" + a, "study.paralel", "unknown key"},
      {"ParallelNegative", "[study]\nparallel = -1  # <-\n" + a, "study.parallel", "out of range"},
  };
}

int marker_line(const std::string& text) {
  const auto pos = text.find("# <-");
  int line = 1;
  for (std::size_t k = 0; k < pos; ++k) line += text[k] == '\n';
  return line;
}

class StudyErrors : public ::testing::TestWithParam<BadStudy> {};

TEST_P(StudyErrors, FileLineAndKey) {
  const BadStudy& c = GetParam();
  ScratchDir dir;
  dir.write("base.toml", tdem::test::kStudyBase2D);
  const std::string text = "[base]\nscenario = \"base.toml\"\n" + c.text;
  const int line = c.name == std::string("NoVariants") ? 1 : marker_line(text);
  try {
    load_study_text(text, "study.toml", dir.path().string());
    FAIL() << "accepted: " << c.name;
  } catch (const tdem::InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.file(), "study.toml") << msg;
    EXPECT_EQ(e.line(), line) << msg;
    EXPECT_EQ(e.key(), c.key) << msg;
    EXPECT_NE(msg.find(c.substring), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(Variants, StudyErrors, ::testing::ValuesIn(bad_studies()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Study, AClashOfTheMergeNamesTheBaseKeyAndTheVariant) {
  ScratchDir dir;
  dir.write("base.toml", tdem::test::kStudyBase2D);
  try {
    load_study_text(
        "[base]\nscenario = \"base.toml\"\n[[variant]]\nname = \"A\"\n"
        "[[variant.particles]]\nradius = 0.0003\n",
        "study.toml", dir.path().string());
    FAIL() << "accepted radius beside the base's radius_min";
  } catch (const tdem::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("base.toml:"), std::string::npos) << msg;
    EXPECT_EQ(e.key().rfind("particles.radius", 0), 0u) << msg;
    EXPECT_NE(msg.find("(variant \"A\")"), std::string::npos) << msg;
  }
}

TEST(Study, EveryExampleStudyLoads) {
  int found = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(TDEM_SOURCE_DIR) + "/examples/studies")) {
    if (e.path().extension() != ".toml") continue;
    ++found;
    SCOPED_TRACE(e.path().string());
    const StudyConfig s = load_study_file(e.path().string());
    EXPECT_GE(s.variants.size(), 2u);
    for (const VariantConfig& v : s.variants) EXPECT_GT(v.scenario.particles.size(), 0u);
  }
  EXPECT_GE(found, 1);
}

TEST(Study, BaseSectionMistakes) {
  ScratchDir dir;
  const std::string v = tdem::test::kStudyVariants;
  auto fails = [&](const std::string& text, const std::string& key, const std::string& what) {
    try {
      load_study_text(text, "study.toml", dir.path().string());
      ADD_FAILURE() << "accepted: " << text;
    } catch (const tdem::InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  fails("[study]\nname = \"x\"\n" + v, "base", "missing section [base]");
  fails("[base]\nscenario = \"nope.toml\"\n" + v, "base.scenario", "no such scenario file");
  fails("[base]\nscenario = \"nope.toml\"\ndefault = true\n" + v, "base.default", "give either");
  fails("[base]\ndefault = true\n[base.simulation]\ndimension = 2\n" + v, "base.simulation",
        "not used with it");
  fails("[base]\ndefault = false\n" + v, "base.default", "set default = true");
}

}  // namespace
