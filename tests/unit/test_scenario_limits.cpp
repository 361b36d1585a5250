// Malformed scenarios beyond those of test_scenario_errors.cpp: the explicit time-step
// limit, huge and tiny numbers, counts that would overflow or exhaust memory, data files
// that are devices or folders, hopeless random insertion, and more syntax and type errors.
// Each must throw tdem::InputError naming the file, the line and the key, and saying what
// is accepted; none may crash, hang or allocate what it cannot hold.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "tdem/core/error.hpp"
#include "tdem/scenario/scenario_builder.hpp"
#include "tdem/scenario/scenario_limits.hpp"
#include "tdem/scenario/scenario_loader.hpp"
#include "tdem/study/scenario_check.hpp"
#include "test_malformed_fixtures.hpp"
#include "test_scenario_helpers.hpp"

namespace {

using tdem::InputError;
using tdem::scenario::load_scenario_text;

using namespace tdem::test::malformed;

/// A lattice block; `marked` puts the marker on its counts line.
std::string lattice(const std::string& counts, bool marked = true) {
  return "[[particles]]\nsource = \"lattice\"\nmaterial = \"iron\"\nspacing = 0.002\n"
         "origin = [0, 0, 0.001]\ncounts = " +
         counts + (marked ? "  # <-\n" : "\n");
}

std::vector<BadCase> bad_cases() {
  return {
      // syntax
      {"UnterminatedString", with_mat("[[material]]\nname = \"iron  # <-\n"), "", "syntax error"},
      {"UnclosedTableHeader", with_sim("[simulation  # <-\n"), "", "syntax error"},
      {"DuplicateKey", with_sim(kSim + "dimension = 2  # <-\n"), "", "syntax error"},
      {"InvalidUtf8", with_mat(kMat + "friction = 0.1 # <- \xff\xfe\n"), "", "syntax error"},
      {"NulByteInAComment", with_mat(kMat + std::string("# <- \0\n", 7)), "", "binary data"},
      // fuzzer finding: toml++ 3.3 reaches __builtin_unreachable on U+01DD after a value
      {"NonAsciiAfterANumber", with_mat(kMat + "friction = 0.1\xc7\x9d  # <-\n"), "",
       "a non-ASCII character outside a string or comment"},
      {"NonAsciiKey", with_mat(kMat + "\xc2\xb5 = 1  # <-\n"), "",
       "a non-ASCII character outside a string or comment"},
      {"NonAsciiAfterAMultiLineString",
       with_mat(kMat + "name2 = '''\n\xc2\xb5 ''' \xc2\xb5  # <-\n"), "", "non-ASCII"},
      {"NonAsciiAfterABrokenNumber", with_mat(kMat + "y = 1(=\"\xc7\x8cise\"  # <-\n"), "",
       "non-ASCII"},
      {"NonAsciiAfterALineEndingBackslash",
       with_mat(kMat + "notes = \"\"\"a\\\n  \xc7\x8c # <-\"\"\"\n"), "", "non-ASCII"},
      // types
      {"BooleanExpected", with_sim(kSim + "rolling_resistance = 1  # <-\n"),
       "simulation.rolling_resistance", "expected true or false, got an integer"},
      {"VectorOfStrings", with_sim(kSim + "gravity = [\"0\", \"0\", \"-9.81\"]  # <-\n"),
       "simulation.gravity", "expected a number, got a string"},
      {"TableWhereValueExpected", with_sim(kSim + "dt = { value = 1e-6 }  # <-\n"), "simulation.dt",
       "expected a number, got a table"},
      {"SectionAsValue", "simulation = 3  # <-\n" + kMat + kFloor + kParticles, "simulation",
       "expected a table ([simulation]), got an integer"},
      {"DateAsNumber", with_mat(kMat + "density = 1979-05-27  # <-\n"), "material.density",
       "expected a number, got a date/time"},
      // unknown keys
      {"UnknownWallKey", with_wall(kFloor + "temprature = 300  # <-\n"), "wall.temprature",
       "unknown key in [wall]; accepted keys:"},
      {"UnknownThermalKey", with_sim(kSim) + "[thermal]\nconductivity = 1  # <-\n",
       "thermal.conductivity", "unknown key in [thermal]"},
      // values
      {"NegativeLatticeRadius",
       with_particles("[[particles]]\nsource = \"lattice\"\nmaterial = \"iron\"\n"
                      "spacing = 0.002\ncounts = [2, 2, 2]\nradius = -0.001  # <-\n"),
       "particles.radius", "-0.001 is out of range; expected radius > 0"},
      {"ZeroRandomRadiusMin",
       with_particles("[[particles]]\nsource = \"random\"\nmaterial = \"iron\"\n"
                      "box_min = [0, 0, 0]\nbox_max = [0.01, 0.01, 0.01]\ncount = 5\n"
                      "radius_min = 0  # <-\nradius_max = 0.001\n"),
       "particles.radius_min", "expected radius_min > 0"},
      {"PoissonAboveHalf", with_mat(kMat + "poisson_ratio = 0.7  # <-\n"), "material.poisson_ratio",
       "0.7 is out of range; expected -1 < nu < 0.5"},
      {"PoissonAtMinusOne", with_mat(kMat + "poisson_ratio = -1  # <-\n"), "material.poisson_ratio",
       "expected -1 < nu < 0.5"},
      {"RestitutionNegative", with_mat(kMat + "restitution = -0.5  # <-\n"), "material.restitution",
       "expected 0 < e <= 1"},
      {"ParticleOutsideCylinder",
       kSim + kMat +
           "[[wall]]\nname = \"die\"\ntype = \"cylinder\"\npoint = [0, 0, 0]\naxis = [0, 0, 1]\n"
           "radius = 0.005\nmaterial = \"iron\"\n"
           "[[particles]]\nmaterial = \"iron\"\nradius = 0.001\n"
           "positions = [[0.02, 0, 0.001]]  # <-\n",
       "particles.positions", "lies outside wall \"die\""},
      {"EmptyMaterialName",
       with_particles("[[particles]]\nmaterial = \"\"  # <-\nradius = 0.001\n"
                      "positions = [[0, 0, 0.001]]\n"),
       "particles.material", "is required"},
      // time step
      {"UnstableExplicitTimeStep", with_sim(kSim + "dt = 1e-4  # <-\n"), "simulation.dt",
       "is above the stable limit of the explicit integration"},
      {"TooManyAutomaticSteps", with_sim("[simulation]\ndimension = 3\nduration = 1e9  # <-\n"),
       "simulation.duration", "expected at most 1e+12 steps"},
      // huge and tiny numbers
      {"HugeRadius",
       with_particles("[[particles]]\nmaterial = \"iron\"\nradius = 1e308  # <-\n"
                      "positions = [[0, 0, 0.001]]\n"),
       "particles.radius", "too large (magnitude above 1e+100)"},
      {"HugeNegativeExponent", with_mat(kMat + "friction = -1e400  # <-\n"), "", "syntax error"},
      {"HugePosition",
       with_particles("[[particles]]\nmaterial = \"iron\"\nradius = 0.001\n"
                      "positions = [[0, 0, 1e300]]  # <-\n"),
       "particles.positions", "too large"},
      {"TinyRadius",
       with_particles("[[particles]]  # <-\nmaterial = \"iron\"\nradius = 1e-200\n"
                      "positions = [[0, 0, 0.001]]\n"),
       "particles", "expected a radius and density whose mass"},
      {"RandomTinyRadii",  // cells of 2e-110 m: the spatial hash's index would overflow
       with_particles("[[particles]]  # <-\nsource = \"random\"\nmaterial = \"iron\"\n"
                      "box_min = [0, 0, 0.5]\nbox_max = [1, 1, 1]\ncount = 3\n"
                      "radius = 1e-110\n"),
       "particles", "expected a radius and density whose mass"},
      {"InfiniteMass",
       with_mat("[[material]]\nname = \"iron\"\ndensity = 1e100\n") +
           "[[particles]]  # <-\nmaterial = \"iron\"\nradius = 1e90\n"
           "positions = [[0, 0, 1e91]]\n",
       "particles", "has mass inf kg"},
      {"LatticeBeyondMagnitude",
       with_particles("[[particles]]  # <-\nsource = \"lattice\"\nmaterial = \"iron\"\n"
                      "spacing = 1e99\ncounts = [20, 1, 1]\norigin = [0, 0, 1e99]\n"
                      "radius = 0.001\n"),
       "particles", "expected coordinates of magnitude at most 1e+100 m"},
      // counts
      {"CountOverflowsInt64",
       with_particles("[[particles]]\nsource = \"random\"\nmaterial = \"iron\"\n"
                      "box_min = [0, 0, 0]\nbox_max = [1, 1, 1]\nradius = 0.001\n"
                      "count = 99999999999999999999  # <-\n"),
       "", "not representable in 64 bits"},
      {"CountAtInt64Max",
       with_particles("[[particles]]\nsource = \"random\"\nmaterial = \"iron\"\n"
                      "box_min = [0, 0, 0]\nbox_max = [1, 1, 1]\nradius = 0.001\n"
                      "count = 9223372036854775807  # <-\n"),
       "particles.count", "expected 1 <= value <= 100000000"},
      {"NegativeCount",
       with_particles("[[particles]]\nsource = \"random\"\nmaterial = \"iron\"\n"
                      "box_min = [0, 0, 0]\nbox_max = [1, 1, 1]\nradius = 0.001\n"
                      "count = -5  # <-\n"),
       "particles.count", "-5 is out of range"},
      {"LatticeCountsProductOverflow", with_particles(lattice("[1000000, 1000000, 1000000]")),
       "particles.counts", "would make 1e+18 particles; expected at most 100000000"},
      {"LatticeCountAboveLimit", with_particles(lattice("[2000000, 1, 1]")), "particles.counts",
       "expected 1 <= value <= 1000000"},
      {"ParticlesOfAllBlocksAboveLimit",
       with_particles(lattice("[1000, 1000, 60]", false) + lattice("[1000, 1000, 60]")),
       "particles.counts", "120000000 with the earlier blocks"},
      // random insertion that cannot work
      {"NormalWindowWithoutProbability",
       with_particles("[[particles]]  # <-\nsource = \"random\"\nmaterial = \"iron\"\n"
                      "box_min = [0, 0, 0]\nbox_max = [0.1, 0.1, 0.1]\ncount = 5\n"
                      "radius_min = 0.001\nradius_max = 0.0010001\ndistribution = \"normal\"\n"
                      "radius_mean = 0.001\nradius_sd = 1e30\n"),
       "particles.distribution", "fell inside [radius_min, radius_max]"},
      {"RandomBoxBehindAWall",
       with_particles("[[particles]]  # <-\nsource = \"random\"\nmaterial = \"iron\"\n"
                      "box_min = [0, 0, -1]\nbox_max = [1, 1, -0.5]\ncount = 1000000\n"
                      "radius = 0.001\nattempts = 100000\n"),
       "particles.count", "in a row without a place"},
  };
}

class ScenarioLimits : public ::testing::TestWithParam<BadCase> {};

TEST_P(ScenarioLimits, ThrowsInputErrorWithFileLineAndKey) {
  const BadCase& c = GetParam();
  const int line = marker_line(c.text);
  ASSERT_GT(line, 0) << "test case without a marker";
  const auto start = std::chrono::steady_clock::now();
  expect_refused(c, line);
  // refused up front, not after trying: even the 1e8-particle requests answer at once
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 20.0);
}

INSTANTIATE_TEST_SUITE_P(ScenarioMalformed, ScenarioLimits, ::testing::ValuesIn(bad_cases()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ScenarioLimitsTimeStep, ExplicitStepAtTheLimitIsAcceptedAndAboveRefused) {
  using namespace tdem::scenario;
  const Scenario s = load_scenario_text(with_sim(kSim), "ok.toml", ".");
  const TimeStepChoice auto_step = choose_time_step(s);
  EXPECT_FALSE(auto_step.explicit_dt);
  // the automatic step always lies below the limit, and the limit is min(T_R, t_c / 10)
  EXPECT_LT(auto_step.dt, auto_step.critical_dt);
  EXPECT_DOUBLE_EQ(auto_step.critical_dt,
                   std::min(auto_step.rayleigh_time, auto_step.hertz_time / 10.0));
  const double limit = auto_step.critical_dt;
  const auto with_dt = [&](double dt) {
    return with_sim(kSim + fmt::format("dt = {:.10g}\n", dt));
  };
  const Scenario at = load_scenario_text(with_dt(0.999 * limit), "ok.toml", ".");
  EXPECT_DOUBLE_EQ(choose_time_step(at).dt, *at.config.simulation.dt);
  try {
    load_scenario_text(with_dt(1.01 * limit), "bad.toml", ".");
    FAIL() << "accepted dt above the stable limit";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find(fmt::format("expected dt <= {:.4g} s", limit)),
              std::string::npos)
        << e.what();
  }
}

TEST(ScenarioLimitsMemory, ParticlesBeyondTheMachinesMemoryAreRefusedBeforeAllocating) {
  const std::uint64_t memory = tdem::scenario::physical_memory_bytes();
  ASSERT_GT(memory, 0u);
  const double needed = 1e8 * tdem::scenario::kBytesPerParticle;
  if (needed <= static_cast<double>(memory)) GTEST_SKIP() << "this machine holds 1e8 particles";
  try {
    load_scenario_text(with_particles(lattice("[1000, 1000, 100]")), "big.toml", ".");
    FAIL() << "accepted 1e8 particles";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "particles.counts");
    EXPECT_NE(std::string(e.what()).find("would need about"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("this machine has"), std::string::npos) << e.what();
  }
}

TEST(ScenarioLimitsLoad, NonAsciiInsideStringsAndCommentsIsAccepted) {
  // "# 20 µm" and "é" in a string are fine; only bare non-ASCII text is refused
  const std::string text = with_mat(
                               "# grains of 20 \xc2\xb5m, 300 \xc2\xb0"
                               "C\n[[material]]\n"
                               "name = \"iron\"  # \xc3\xa9\nyoungs_modulus = 1e7\n") +
                           "[output]\nprogress_interval = 0 # \"\xc2\xb5\n";
  const auto s = load_scenario_text(text, "ok.toml", ".");
  EXPECT_EQ(s.particles.size(), 2u);
}

TEST(ScenarioLimitsLoad, LowerLimitsRefuseWhatTheDefaultsAccept) {
  tdem::scenario::LoadLimits small;
  small.max_particles = 100;
  const std::string text = with_particles(lattice("[5, 5, 5]"));
  EXPECT_EQ(load_scenario_text(text, "ok.toml", ".").particles.size(), 125u);
  try {
    load_scenario_text(text, "bad.toml", ".", small);
    FAIL() << "accepted 125 particles with a limit of 100";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected at most 100 particles"), std::string::npos)
        << e.what();
  }
}

TEST(ScenarioLimitsFiles, DataFilesMustBeRegularFilesOfBoundedSize) {
  tdem::test::ScratchDir dir;
  dir.write("bed.csv", "x, y, z, radius\n0, 0, 0.001, 0.001\n0.003, 0, 0.001, 0.001\n");
  const auto csv = [&](const std::string& file) {
    return kSim + kMat + kFloor +
           "[[particles]]\nsource = \"csv\"\nmaterial = \"iron\"\nfile = \"" + file + "\"\n";
  };
  EXPECT_EQ(load_scenario_text(csv("bed.csv"), "ok.toml", dir.path().string()).particles.size(),
            2u);
  const auto refused = [&](const std::string& file, const char* why,
                           const tdem::scenario::LoadLimits& limits = {}) {
    try {
      load_scenario_text(csv(file), "bad.toml", dir.path().string(), limits);
      ADD_FAILURE() << "accepted " << file;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "particles.file");
      EXPECT_EQ(e.line(), 15);
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  refused("/dev/zero", "is not a regular file");  // would never end
  refused(".", "is a directory");
  refused("missing.csv", "does not exist");
  tdem::scenario::LoadLimits small;
  small.max_data_file_bytes = 16;
  refused("bed.csv", "expected at most 16 bytes", small);
}

TEST(ScenarioLimitsFiles, DumpCoordinatesScaledBeyondTheLimitAreRefused) {
  tdem::test::ScratchDir dir;
  // scaled coordinates in a box of 1e300 m: the centre lands at 8e299 m
  dir.write("huge.dump",
            "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n"
            "-1e300 1e300\n-1e300 1e300\n-1e300 1e300\nITEM: ATOMS id xs ys zs radius\n"
            "1 0.9 0.5 0.5 0.001\n");
  try {
    load_scenario_text(kSim + kMat +
                           "[[particles]]\nsource = \"lammps_dump\"\nmaterial = \"iron\"\n"
                           "file = \"huge.dump\"\n",
                       "bad.toml", dir.path().string());
    FAIL() << "accepted a centre at 8e299 m";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir.file("huge.dump"));
    EXPECT_EQ(e.line(), 10);
    EXPECT_NE(std::string(e.what()).find("expected coordinates of magnitude at most 1e+100 m"),
              std::string::npos)
        << e.what();
  }
}

TEST(ScenarioLimitsFiles, ScenarioFromADeviceIsReadUpToTheLimitOnly) {
  try {
    tdem::scenario::load_scenario_file("/dev/zero");
    FAIL() << "accepted /dev/zero";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than"), std::string::npos) << e.what();
  }
}

TEST(ScenarioLimitsThermal, UnstableThermalStepNamesTheLineOfInterval) {
  std::string text = tdem::test::kTinyScenario3D;
  text.replace(text.find("[0.003, 0, 0.001]"), 17, "[0.0019995, 0, 0.001]");  // touching
  text += "[thermal]\ninterval = 1000000000\n";
  const auto sc = load_scenario_text(text, "t.toml", ".");
  try {
    tdem::study::check_scenario_setup(sc);
    FAIL() << "accepted an unstable thermal step";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "thermal.interval");
    EXPECT_EQ(e.line(), 21);
    EXPECT_NE(std::string(e.what()).find("exceeds the explicit stability limit"),
              std::string::npos);
  }
  text += "substep = true\n";
  const auto ok = tdem::study::check_scenario_setup(load_scenario_text(text, "t.toml", "."));
  EXPECT_GT(ok.thermal_step, ok.thermal_limit);
  EXPECT_EQ(ok.initial_contacts, 1);  // the pair; the spheres just touch the floor
}

}  // namespace
