// Particle sources: CSV and LAMMPS dump import (round trips through small files), random
// insertion (reproducible, non-overlapping, inside box and walls) and lattices (counts and
// neighbour distances).
#include <gtest/gtest.h>

#include <cmath>

#include "tdem/core/error.hpp"
#include "tdem/io/snapshot_csv.hpp"
#include "tdem/scenario/scenario_builder.hpp"
#include "tdem/scenario/scenario_checks.hpp"
#include "tdem/scenario/scenario_loader.hpp"
#include "test_scenario_helpers.hpp"

namespace {

using namespace tdem::scenario;
using tdem::test::ScratchDir;

const std::string kHead3D =
    "[simulation]\ndimension = 3\nduration = 0.001\nseed = 5\n"
    "[[material]]\nname = \"iron\"\n[[material]]\nname = \"steel\"\n";
const std::string kHead2D =
    "[simulation]\ndimension = 2\nduration = 0.001\n"
    "[[material]]\nname = \"iron\"\n[[material]]\nname = \"steel\"\n";

Scenario load(const ScratchDir& dir, const std::string& text) {
  return load_scenario_file(dir.write("scenario.toml", text));
}

TEST(ScenarioSources, CsvImportRoundTrip) {
  ScratchDir dir;
  dir.write("bed.csv",
            "# a comment line\n"
            "x, y, z, radius, vx, vy, vz, temperature, material\n"
            "0.0, 0.0, 0.001, 0.001, 0.5, 0, 0, 310, iron\n"
            "0.003, 0.0, 0.001, 0.0012, 0, -1, 0, 320, steel\n"
            "\n"
            "0.0, 0.004, 0.001, 0.0008, 0, 0, 2.5, 330, iron\n");
  const Scenario s = load(dir, kHead3D + "[[particles]]\nsource = \"csv\"\nfile = \"bed.csv\"\n");
  ASSERT_EQ(s.particles.size(), 3u);
  EXPECT_DOUBLE_EQ(s.particles[1].x[0], 0.003);
  EXPECT_DOUBLE_EQ(s.particles[1].radius, 0.0012);
  EXPECT_DOUBLE_EQ(s.particles[1].v[1], -1.0);
  EXPECT_DOUBLE_EQ(s.particles[2].v[2], 2.5);
  EXPECT_DOUBLE_EQ(s.particles[2].temperature, 330.0);
  EXPECT_EQ(s.particles[0].material, 0);
  EXPECT_EQ(s.particles[1].material, 1);
  EXPECT_EQ(s.particles[2].line, 6);
}

TEST(ScenarioSources, SnapshotLoadsBackAsCsvSource) {
  ScratchDir dir;
  const Scenario a = load(dir, kHead2D +
                                   "[[particles]]\nsource = \"lattice\"\nmaterial = \"steel\"\n"
                                   "spacing = 0.002\ncounts = [4, 3]\ntemperature = 350\n");
  tdem::Simulation<2> sim;
  build_simulation<2>(a, choose_time_step(a), sim);
  sim.setup();
  dir.write("snap.csv", tdem::io::snapshot_csv<2>(sim));
  const Scenario b = load(dir, kHead2D + "[[particles]]\nsource = \"csv\"\nfile = \"snap.csv\"\n");
  ASSERT_EQ(b.particles.size(), a.particles.size());
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    EXPECT_NEAR(b.particles[i].x[0], a.particles[i].x[0], 1e-12);
    EXPECT_NEAR(b.particles[i].x[1], a.particles[i].x[1], 1e-12);
    EXPECT_DOUBLE_EQ(b.particles[i].radius, a.particles[i].radius);
    EXPECT_DOUBLE_EQ(b.particles[i].temperature, 350.0);
    EXPECT_EQ(b.particles[i].material, 1);
  }
}

TEST(ScenarioSources, CsvErrorsNameTheDataFileLineAndColumn) {
  ScratchDir dir;
  dir.write("bad.csv", "x,y,z,radius\n0,0,0.001,0.001\n0.01,0,0.001,abc\n");
  try {
    load(dir,
         kHead3D + "[[particles]]\nsource = \"csv\"\nfile = \"bad.csv\"\nmaterial = \"iron\"\n");
    FAIL();
  } catch (const tdem::InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "radius");
    EXPECT_NE(std::string(e.what()).find("bad.csv:3: 'radius': \"abc\""), std::string::npos)
        << e.what();
  }
  dir.write("cols.csv", "x,y,z,r\n0,0,0.001,0.001\n");
  EXPECT_THROW(load(dir, kHead3D + "[[particles]]\nsource = \"csv\"\nfile = \"cols.csv\"\n"
                                   "material = \"iron\"\n"),
               tdem::InputError);
  // no material column and none in the block
  dir.write("nomat.csv", "x,y,z,radius\n0,0,0.001,0.001\n");
  EXPECT_THROW(load(dir, kHead3D + "[[particles]]\nsource = \"csv\"\nfile = \"nomat.csv\"\n"),
               tdem::InputError);
  try {
    load(dir, kHead3D + "[[particles]]\nsource = \"csv\"\nfile = \"missing.csv\"\n");
    FAIL();
  } catch (const tdem::InputError& e) {
    EXPECT_EQ(e.key(), "particles.file");
    EXPECT_EQ(e.line(), 11);
  }
}

const char* kDump =
    "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp ff\n"
    "0 0.1\n0 0.1\n0 0.1\nITEM: ATOMS id type x y z vx vy vz radius fx\n"
    "1 1 0.01 0.01 0.01 0 0 0 0.001 0\n2 1 0.02 0.01 0.01 0 0 0 0.001 0\n"
    "ITEM: TIMESTEP\n1000\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp ff\n"
    "0 0.1\n0 0.1\n0 0.1\nITEM: ATOMS id type x y z vx vy vz radius fx\n"
    "3 2 0.05 0.05 0.002 0 0 -1 0.002 9\n"
    "1 1 0.01 0.02 0.001 0.5 0 0 0.001 9\n"
    "2 1 0.03 0.02 0.001 0 0.25 0 0.001 9\n";

TEST(ScenarioSources, LammpsDumpUsesTheLastTimestep) {
  ScratchDir dir;
  dir.write("bed.dump", kDump);
  const Scenario s = load(dir, kHead3D +
                                   "[[particles]]\nsource = \"lammps_dump\"\nfile = \"bed.dump\"\n"
                                   "types = [\"iron\", \"steel\"]\ntemperature = 333\n");
  ASSERT_EQ(s.particles.size(), 3u);
  // sorted by id
  EXPECT_DOUBLE_EQ(s.particles[0].x[1], 0.02);
  EXPECT_DOUBLE_EQ(s.particles[0].v[0], 0.5);
  EXPECT_DOUBLE_EQ(s.particles[1].v[1], 0.25);
  EXPECT_DOUBLE_EQ(s.particles[2].x[2], 0.002);
  EXPECT_DOUBLE_EQ(s.particles[2].radius, 0.002);
  EXPECT_EQ(s.particles[0].material, 0);
  EXPECT_EQ(s.particles[2].material, 1);
  EXPECT_DOUBLE_EQ(s.particles[2].temperature, 333.0);
}

TEST(ScenarioSources, LammpsDumpIn2DUsesXAndY) {
  ScratchDir dir;
  dir.write("bed.dump", kDump);
  const Scenario s = load(dir, kHead2D +
                                   "[[particles]]\nsource = \"lammps_dump\"\nfile = \"bed.dump\"\n"
                                   "material = \"iron\"\n");
  ASSERT_EQ(s.particles.size(), 3u);
  EXPECT_DOUBLE_EQ(s.particles[1].x[0], 0.03);
  EXPECT_DOUBLE_EQ(s.particles[1].x[1], 0.02);
  EXPECT_DOUBLE_EQ(s.particles[1].x[2], 0.0);
}

TEST(ScenarioSources, TruncatedDumpIsAnInputError) {
  ScratchDir dir;
  std::string dump = kDump;
  dump.resize(dump.rfind("2 1 0.03"));
  dir.write("cut.dump", dump);
  EXPECT_THROW(load(dir, kHead3D + "[[particles]]\nsource = \"lammps_dump\"\n"
                                   "file = \"cut.dump\"\nmaterial = \"iron\"\n"),
               tdem::InputError);
}

const std::string kRandom =
    "[[wall]]\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\nmaterial = \"iron\"\n"
    "[[wall]]\ntype = \"cylinder\"\npoint = [0, 0, 0]\naxis = [0, 0, 1]\nradius = 0.01\n"
    "material = \"iron\"\n"
    "[[particles]]\nsource = \"random\"\nmaterial = \"iron\"\n"
    "box_min = [-0.01, -0.01, 0]\nbox_max = [0.01, 0.01, 0.02]\ncount = 300\n"
    "radius_min = 0.0007\nradius_max = 0.001\n";

TEST(ScenarioSources, RandomInsertionIsReproducibleAndNonOverlapping) {
  ScratchDir dir;
  const Scenario a = load(dir, kHead3D + kRandom);
  const Scenario b = load(dir, kHead3D + kRandom);
  ASSERT_EQ(a.particles.size(), 300u);
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    EXPECT_EQ(a.particles[i].x, b.particles[i].x);
    EXPECT_EQ(a.particles[i].radius, b.particles[i].radius);
  }
  // brute-force oracle: no pair overlaps, every particle inside box, floor and die
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    const auto& p = a.particles[i];
    EXPECT_GE(p.radius, 0.0007);
    EXPECT_LE(p.radius, 0.001);
    for (int d = 0; d < 3; ++d) {
      EXPECT_GE(p.x[d] - p.radius, (d == 2 ? 0.0 : -0.01));
      EXPECT_LE(p.x[d] + p.radius, (d == 2 ? 0.02 : 0.01));
    }
    for (const auto& w : a.config.walls) EXPECT_GE(wall_clearance(w, p.x), p.radius);
    for (std::size_t j = i + 1; j < a.particles.size(); ++j) {
      const auto& q = a.particles[j];
      EXPECT_GE(std::sqrt(distance2(p.x, q.x)), p.radius + q.radius);
    }
  }
  // another seed, another packing
  std::string other = kHead3D + kRandom;
  other.replace(other.find("seed = 5"), 8, "seed = 6");
  const Scenario c = load(dir, other);
  EXPECT_NE(a.particles[0].x, c.particles[0].x);
}

TEST(ScenarioSources, RandomInsertionAvoidsEarlierBlocks) {
  ScratchDir dir;
  const Scenario s = load(dir, kHead3D + kRandom +
                                   "[[particles]]\nsource = \"random\"\nmaterial = \"steel\"\n"
                                   "box_min = [-0.01, -0.01, 0]\nbox_max = [0.01, 0.01, 0.02]\n"
                                   "count = 100\nradius = 0.0008\n");
  EXPECT_EQ(s.particles.size(), 400u);  // check_particles found no overlap across blocks
}

TEST(ScenarioSources, TriangularLatticeCountsAndSpacing) {
  ScratchDir dir;
  const Scenario s = load(dir, kHead2D +
                                   "[[particles]]\nsource = \"lattice\"\nmaterial = \"iron\"\n"
                                   "spacing = 0.002\ncounts = [7, 5]\norigin = [0.1, 0.2]\n");
  ASSERT_EQ(s.particles.size(), 35u);
  EXPECT_DOUBLE_EQ(s.particles[0].radius, 0.001);
  EXPECT_DOUBLE_EQ(s.particles[0].x[0], 0.1);
  EXPECT_DOUBLE_EQ(s.particles[0].x[1], 0.2);
  double d_min = 1.0;
  int interior_six = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    int near = 0;
    for (std::size_t j = 0; j < s.particles.size(); ++j) {
      if (i == j) continue;
      const double d = std::sqrt(distance2(s.particles[i].x, s.particles[j].x));
      d_min = std::min(d_min, d);
      near += std::abs(d - 0.002) < 1e-12;
    }
    interior_six += near == 6;
  }
  EXPECT_NEAR(d_min, 0.002, 1e-12);
  EXPECT_EQ(interior_six, (7 - 2) * (5 - 2));  // every interior site has 6 neighbours
}

TEST(ScenarioSources, FccLatticeCountsAndSpacing) {
  ScratchDir dir;
  const Scenario s = load(dir, kHead3D +
                                   "[[particles]]\nsource = \"lattice\"\nmaterial = \"iron\"\n"
                                   "spacing = 0.002\ncounts = [6, 6, 6]\nradius = 0.0009\n");
  ASSERT_EQ(s.particles.size(), 216u);
  EXPECT_DOUBLE_EQ(s.particles[0].radius, 0.0009);
  double d_min = 1.0;
  int max_near = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    int near = 0;
    for (std::size_t j = 0; j < s.particles.size(); ++j) {
      if (i == j) continue;
      const double d = std::sqrt(distance2(s.particles[i].x, s.particles[j].x));
      d_min = std::min(d_min, d);
      near += std::abs(d - 0.002) < 1e-9;
    }
    max_near = std::max(max_near, near);
  }
  EXPECT_NEAR(d_min, 0.002, 1e-12);
  EXPECT_EQ(max_near, 12);  // close packing: 12 touching neighbours inside the block
}

}  // namespace

TEST(ScenarioSources, RandomInsertionDrawsLognormalRadiiInsideTheWindow) {
  ScratchDir dir;
  const std::string text =
      kHead3D +
      "[[particles]]\nsource = \"random\"\nmaterial = \"iron\"\n"
      "box_min = [0, 0, 0]\nbox_max = [0.05, 0.05, 0.05]\ncount = 2000\n"
      "radius_min = 0.0002\nradius_max = 0.002\ndistribution = \"lognormal\"\n"
      "radius_mean = 0.0006\nradius_sd = 0.25\n";
  const Scenario a = load(dir, text);
  ASSERT_EQ(a.particles.size(), 2000u);
  double mean_log = 0.0;
  for (const auto& p : a.particles) {
    EXPECT_GE(p.radius, 0.0002);
    EXPECT_LE(p.radius, 0.002);
    mean_log += std::log(p.radius) / 2000.0;
  }
  // the window holds > 99.99 % of the distribution: ln R has mean ln(median) within 5
  // standard errors (0.25 / sqrt(2000) = 0.0056)
  EXPECT_NEAR(mean_log, std::log(0.0006), 5 * 0.0056);
  // a median outside the window is refused with its key
  try {
    load(dir, kHead3D + "[[particles]]\nsource = \"random\"\nmaterial = \"iron\"\n"
                        "box_min = [0, 0, 0]\nbox_max = [0.05, 0.05, 0.05]\ncount = 10\n"
                        "radius_min = 0.0002\nradius_max = 0.002\ndistribution = \"normal\"\n"
                        "radius_mean = 0.003\nradius_sd = 0.0001\n");
    FAIL() << "expected an InputError";
  } catch (const tdem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("radius_mean"), std::string::npos) << e.what();
  }
}
