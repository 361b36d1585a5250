// Malformed scenarios: each must throw tdem::InputError (exit code 2 in the CLI) whose
// message names the file, the line and the key, and says what is accepted.
#include <gtest/gtest.h>

#include <string>

#include "tdem/core/error.hpp"
#include "tdem/scenario/scenario_loader.hpp"
#include "test_malformed_fixtures.hpp"

namespace {

using namespace tdem::test::malformed;

std::vector<BadCase> bad_cases() {
  return {
      {"UnknownKey", with_sim(kSim + "time_stepp = 1e-6  # <-\n"), "simulation.time_stepp",
       "unknown key"},
      {"UnknownSection", kSim + kMat + kFloor + kParticles + "[outputs]  # <-\nx = 1\n", "outputs",
       "unknown key"},
      {"WrongType", with_sim("[simulation]\ndimension = 3\nduration = \"long\"  # <-\n"),
       "simulation.duration", "expected a number, got a string"},
      {"IntegerExpected", with_sim("[simulation]\ndimension = 3.0  # <-\nduration = 1\n"),
       "simulation.dimension", "expected an integer"},
      {"BadDimension", with_sim("[simulation]\ndimension = 4  # <-\nduration = 1\n"),
       "simulation.dimension", "expected 2 <= value <= 3"},
      {"GravityLength", with_sim(kSim + "gravity = [0, -9.81]  # <-\n"), "simulation.gravity",
       "vector of 3 numbers"},
      {"DtSafetyAboveOne", with_sim(kSim + "dt_safety = 1.5  # <-\n"), "simulation.dt_safety",
       "expected 0 < dt_safety <= 1"},
      {"UnknownChoice", with_sim(kSim + "damping_model = \"viscous\"  # <-\n"),
       "simulation.damping_model", "expected one of \"calibrated\", \"liggghts\""},
      {"ThermalIntervalZero", with_sim(kSim) + "[thermal]\ninterval = 0  # <-\n",
       "thermal.interval", "expected 1 <= value"},
      {"ZeroRadius",
       with_particles("[[particles]]\nmaterial = \"iron\"\nradius = 0  # <-\n"
                      "positions = [[0, 0, 0.001]]\n"),
       "particles.radius", "0 is out of range; expected radius > 0"},
      {"NegativeRadii",
       with_particles("[[particles]]\nmaterial = \"iron\"\nradii = [0.001, -0.001]  # <-\n"
                      "positions = [[0, 0, 0.001], [0.003, 0, 0.001]]\n"),
       "particles.radii", "expected radius > 0"},
      {"PoissonAtHalf", with_mat(kMat + "poisson_ratio = 0.5  # <-\n"), "material.poisson_ratio",
       "0.5 is out of range; expected -1 < nu < 0.5"},
      {"RestitutionZero", with_mat(kMat + "restitution = 0  # <-\n"), "material.restitution",
       "expected 0 < e <= 1"},
      {"RestitutionAboveOne", with_mat(kMat + "restitution = 1.2  # <-\n"), "material.restitution",
       "1.2 is out of range; expected 0 < e <= 1"},
      {"NegativeModulus", with_mat("[[material]]\nname = \"iron\"\nyoungs_modulus = -1  # <-\n"),
       "material.youngs_modulus", "expected E > 0"},
      {"ZeroSpecificHeat", with_mat(kMat + "specific_heat = 0  # <-\n"), "material.specific_heat",
       "expected c > 0"},
      {"NegativeFriction", with_mat(kMat + "friction = -0.1  # <-\n"), "material.friction",
       "expected mu >= 0"},
      {"UnknownContactLaw", with_mat(kMat + "contact_law = \"hooke\"  # <-\n"),
       "material.contact_law",
       "\"hooke\" is not a contact law; use one of \"hertz_mindlin\", \"hooke_hysteresis\""},
      {"KeyOfAnotherLaw", with_mat(kMat + "loading_stiffness = 1e5  # <-\n"),
       "material.loading_stiffness",
       "belongs to contact_law = \"hooke_hysteresis\"; this material uses \"hertz_mindlin\""},
      {"HysteresisWithoutUnloading",
       with_mat("[[material]]  # <-\nname = \"iron\"\ncontact_law = \"hooke_hysteresis\"\n"
                "loading_stiffness = 1e5\n"),
       "material.unloading_stiffness",
       "is required with contact_law = \"hooke_hysteresis\" (k2 [N/m], k2 > 0)"},
      {"HysteresisNegativeStiffness",
       with_mat(kMat + "contact_law = \"hooke_hysteresis\"\nloading_stiffness = -1  # <-\n"
                       "unloading_stiffness = 2e5\n"),
       "material.loading_stiffness", "expected k1 > 0"},
      {"HysteresisUnloadingSofter",
       with_mat(kMat + "contact_law = \"hooke_hysteresis\"\nloading_stiffness = 2e5\n"
                       "unloading_stiffness = 1e5  # <-\n"),
       "material.unloading_stiffness", "expected unloading_stiffness >= loading_stiffness"},
      {"HysteresisWithRestitution",
       with_mat(kMat + "contact_law = \"hooke_hysteresis\"\nloading_stiffness = 1e5\n"
                       "unloading_stiffness = 2e5\nrestitution = 0.5  # <-\n"),
       "material.restitution", "its restitution follows from its stiffnesses"},
      {"MaterialsOfTwoLaws",
       with_mat(kMat + "[[material]]  # <-\nname = \"lead\"\ncontact_law = \"hooke_hysteresis\"\n"
                       "loading_stiffness = 1e5\nunloading_stiffness = 2e5\n"),
       "contact_law", "use different contact laws; name the law of their contacts"},
      {"DuplicateMaterial", with_mat(kMat + "[[material]]\nname = \"iron\"  # <-\n"),
       "material.name", "already defined"},
      {"MissingMaterial",
       with_particles("[[particles]]\nmaterial = \"steel\"  # <-\nradius = 0.001\n"
                      "positions = [[0, 0, 0.001]]\n"),
       "particles.material", "material \"steel\" is not defined; defined materials: iron"},
      {"WallMaterialMissing",
       with_wall("[[wall]]\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\nmaterial = \"glass\"  # <-\n"),
       "wall.material", "not defined"},
      {"ZeroNormal", with_wall("[[wall]]\npoint = [0, 0, 0]\nnormal = [0, 0, 0]  # <-\n"),
       "wall.normal", "zero vector"},
      {"FixedTemperatureWallWithoutTemperature",
       with_wall("[[wall]]  # <-\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\nmaterial = \"iron\"\n"
                 "thermal = \"fixed_temperature\"\n"),
       "wall.temperature", "is required"},
      {"CylinderIn2D",
       "[simulation]\ndimension = 2\nduration = 1\n" + kMat +
           "[[wall]]\ntype = \"cylinder\"  # <-\npoint = [0, 0]\naxis = [0, 1]\nradius = 1\n",
       "wall.type", "need dimension = 3"},
      {"PairWithUndefinedMaterial",
       kSim + kMat +
           "[[material_pair]]\nmaterials = [\"iron\", \"steel\"]  # <-\nfriction = 0.1\n" + kFloor +
           kParticles,
       "material_pair.materials", "\"steel\" is not defined"},
      {"OverlappingParticles",
       with_particles("[[particles]]\nmaterial = \"iron\"\nradius = 0.001\npositions = [\n"
                      "  [0, 0, 0.001],\n  [0.0015, 0, 0.001],  # <-\n]\n"),
       "particles.positions", "overlaps particle 0"},
      {"ParticleOutsideWall",
       with_particles("[[particles]]\nmaterial = \"iron\"\nradius = 0.001\n"
                      "positions = [[0, 0, -0.002]]  # <-\n"),
       "particles.positions", "lies outside wall \"floor\""},
      {"ParticleCutsIntoWall",
       with_particles("[[particles]]\nmaterial = \"iron\"\nradius = 0.001\n"
                      "positions = [[0, 0, 0.0005]]  # <-\n"),
       "particles.positions", "cuts into wall \"floor\""},
      {"RandomInsertionBeyondClosePacking",
       with_particles("[[particles]]  # <-\nsource = \"random\"\nmaterial = \"iron\"\n"
                      "box_min = [0, 0, 0]\nbox_max = [0.01, 0.01, 0.01]\ncount = 2000\n"
                      "radius = 0.001\n"),
       "particles.count", "more than random close packing"},
      {"RandomInsertionGivesUp",
       with_particles("[[particles]]  # <-\nsource = \"random\"\nmaterial = \"iron\"\n"
                      "box_min = [0, 0, 0]\nbox_max = [0.01, 0.01, 0.01]\ncount = 120\n"
                      "radius = 0.001\nattempts = 20\n"),
       "particles.count", "placed only"},
      {"LatticeCounts",
       with_particles("[[particles]]\nsource = \"lattice\"\nmaterial = \"iron\"\n"
                      "spacing = 0.002\ncounts = [2, 2]  # <-\n"),
       "particles.counts", "expected 3 counts"},
      {"KeyOfAnotherSource",
       with_particles("[[particles]]\nsource = \"lattice\"\nmaterial = \"iron\"\n"
                      "spacing = 0.002\ncounts = [2, 2, 2]\norigin = [0, 0, 0.001]\n"
                      "box_min = [0, 0, 0]  # <-\n"),
       "particles.box_min", "unknown key"},
      {"HugeFloat", with_sim("[simulation]\ndimension = 3\nduration = 1e400  # <-\n"), "",
       "syntax error"},
      {"HugeInteger", with_sim(kSim + "seed = 99999999999999999999  # <-\n"), "",
       "not representable in 64 bits"},
      {"HugeValue", with_mat(kMat + "density = 1e200  # <-\n"), "material.density", "too large"},
      {"InfiniteValue", with_sim("[simulation]\ndimension = 3\nduration = inf  # <-\n"),
       "simulation.duration", "not a finite number"},
      {"SyntaxError", with_sim("[simulation]\ndimension = = 3  # <-\nduration = 1\n"), "",
       "syntax error"},
      {"EmptyFile", "", "", "empty", 1},
      {"OnlyWhitespace", "  \n\n \t\n", "", "empty", 1},
      {"OnlyComments", "# nothing here\n", "", "no settings", 1},
      {"BinaryJunk",
       std::string("\x7f"
                   "ELF\x02\x01\x01\0\0\0\0\0\0\0\0\0",
                   16),
       "", "binary data", 1},
      {"MissingSimulation", kMat + kFloor + kParticles, "simulation", "missing section", 1},
      {"NoParticles", kSim + kMat + kFloor, "particles", "no particles", 1},
      {"RegionSetsNothing",
       kSim + kMat + kFloor + kParticles + "[[region]]\nmin = [0, 0, 0]  # <-\nmax = [1, 1, 1]\n",
       "region.min", "sets nothing"},
  };
}

class ScenarioErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(ScenarioErrors, ThrowsInputErrorWithFileLineAndKey) {
  const BadCase& c = GetParam();
  const int line = c.line > 0 ? c.line : marker_line(c.text);
  ASSERT_GT(line, 0) << "test case without a marker";
  expect_refused(c, line);
}

INSTANTIATE_TEST_SUITE_P(ScenarioMalformed, ScenarioErrors, ::testing::ValuesIn(bad_cases()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ScenarioErrorsFile, MissingFileIsAnInputError) {
  EXPECT_THROW(tdem::scenario::load_scenario_file("/nonexistent/scenario.toml"), tdem::InputError);
}

}  // namespace
