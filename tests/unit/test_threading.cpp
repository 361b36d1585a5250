// The step with 1 and with several OpenMP threads: the same run to round-off (positions,
// velocities, temperatures, the ledger), and a given thread count reproducible bit for bit;
// the vectorised pair kernel against the scalar reference loop, to round-off; a wall's
// contact history kept with its particle when the wall's candidate list is rebuilt.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "tdem/contact/contact_laws.hpp"
#include "tdem/sim/simulation.hpp"
#include "tdem/validation/scenes.hpp"
#include "test_run_compare.hpp"

namespace {

using namespace tdem;

/// A dense, slightly compressed and shaken FCC packing of 2 materials in a box of 5 walls
/// (open top, one hot wall), some particles held: every kernel path runs, contacts open
/// and close.
// `variant`: the packing as it is (two materials, a few held particles on the floor), or
// one of the kinds of packing that take the pair kernel's other paths
// (hysteretic: the two materials on the law hooke_hysteresis, held particles too)
enum class Packing { held_and_two_materials, free_two_materials, free_one_material, hysteretic };

Simulation<3> dense_packing(int threads, bool reference_kernel = false, bool more_walls = false,
                            Packing variant = Packing::held_and_two_materials) {
  Simulation<3> sim;
  Material iron_m = validation::make_material("iron", 1e8, 0.29, 7800, 0.5, 0.3);
  Material steel_m = validation::make_material("steel", 2e8, 0.3, 7850, 0.6, 0.4);
  if (variant == Packing::hysteretic) {  // about as stiff as Hertz at these overlaps
    for (Material* m : {&iron_m, &steel_m}) m->contact_law = *find_law("hooke_hysteresis");
    iron_m.law_values = {5e3, 2e4, NAN, NAN, NAN, NAN};     // k1, k2 [N/m]
    steel_m.law_values = {1e4, 2.5e4, 3e3, NAN, NAN, NAN};  // and k_t
  }
  const int iron = sim.materials.add(iron_m);
  const int steel = sim.materials.add(steel_m);
  sim.materials.finalize(DampingModel::calibrated);
  const double a = 2.0e-3 * std::sqrt(2.0), r = 1.004e-3;  // neighbours 2 mm apart, 8 um overlap
  const int nx = 10, nz = 12;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 2 * nz; ++k)
    for (int j = 0; j < 2 * nx; ++j)
      for (int i = 0; i < 2 * nx; ++i) {
        if ((i + j + k) % 2) continue;
        const Vec3 x{
            {i * a / 2 + 1e-6 * u(rng), j * a / 2 + 1e-6 * u(rng), k * a / 2 + 1e-6 * u(rng)}};
        const bool one_material = variant == Packing::free_one_material;
        const std::size_t p = sim.particles.add(x, r * (1.0 + 0.01 * u(rng)),
                                                (i + k) % 3 == 0 && !one_material ? steel : iron,
                                                300.0 + 400.0 * (k < 6) + 10.0 * u(rng));
        sim.particles.v[p] = Vec3{{0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng)}};
        if (variant == Packing::held_and_two_materials || variant == Packing::hysteretic) {
          if (k == 0 && i % 4 == 0) sim.particles.flags[p] |= kFixedMotion;
        } else {  // spinning: the tangential law sees R_i w_i + R_j w_j
          sim.particles.w[p] = Vec3{{50.0 * u(rng), 50.0 * u(rng), 50.0 * u(rng)}};
        }
      }
  const double hi = (nx - 0.5) * a + 0.999e-3;
  auto wall = [&](Vec3 point, Vec3 normal) {
    return &test::add_plane_wall(sim, point, normal, steel);
  };
  wall(Vec3{{-0.999e-3, 0, 0}}, Vec3{{1, 0, 0}});
  wall(Vec3{{hi, 0, 0}}, Vec3{{-1, 0, 0}});
  wall(Vec3{{0, -0.999e-3, 0}}, Vec3{{0, 1, 0}});
  wall(Vec3{{0, hi, 0}}, Vec3{{0, -1, 0}});
  Wall<3>* floor = wall(Vec3{{0, 0, -0.999e-3}}, Vec3{{0, 0, 1}});
  floor->thermal = WallThermal::fixed_temperature;
  floor->temperature = 350.0;
  if (more_walls) {
    // a heated side wall, and a cylinder around the box that the corner columns touch
    sim.walls[1].thermal = WallThermal::heat_flux;
    sim.walls[1].heat_flux = 2e5;  // [W/m^2]
    Wall<3>* drum = wall(Vec3{{0.5 * (hi - 0.999e-3), 0.5 * (hi - 0.999e-3), 0}}, Vec3{{0, 0, 1}});
    drum->kind = WallKind::cylinder;
    drum->radius = std::sqrt(2.0) * 0.5 * (nx - 0.5) * a + r - 3e-6;
  }
  test::finish_kernel_test_scene(sim, threads, reference_kernel);
  return sim;
}

using test::expect_same_run;

TEST(Threading, OneAndSeveralThreadsAgreeToRoundOff) {
  Simulation<3> serial = dense_packing(1);
  ASSERT_GT(serial.particles.size(), 2000u);
  ASSERT_GT(serial.stats().particle_contacts, 10000);
  serial.run(400);
  for (int threads : {2, 3}) {
    Simulation<3> parallel = dense_packing(threads);
    parallel.run(400);
    expect_same_run(serial, parallel, 1e-9);
  }
  // the run did something: contacts opened and heat was made
  EXPECT_GT(serial.ledger().friction_heat + serial.ledger().damping_heat, 0.0);
  EXPECT_GT(serial.ledger().heat_walls, 0.0);
}

// The vectorised pair kernel against the scalar loop over evaluate_contact (both
// materials, held particles, contacts that open): the same run to round-off.
TEST(Threading, VectorisedKernelMatchesTheScalarReference) {
  for (bool more_walls : {false, true}) {
    Simulation<3> reference = dense_packing(1, true, more_walls);
    reference.run(400);
    for (int threads : {1, 2}) {
      Simulation<3> vectorised = dense_packing(threads, false, more_walls);
      vectorised.run(400);
      expect_same_run(reference, vectorised, 1e-9);
    }
    if (!more_walls) {  // the reference kernel's own parts on two threads
      Simulation<3> reference_2 = dense_packing(2, true);
      reference_2.run(400);
      expect_same_run(reference, reference_2, 1e-9);
    }
    EXPECT_NE(reference.ledger().mindlin_work, 0.0);  // tangential stiffness changed work
    if (more_walls) {
      EXPECT_GT(reference.walls.back().contacts, 0);  // the drum touches
      EXPECT_LT(reference.walls[1].heat, 0.0);        // the heated wall gave heat
    }
  }
}

// Without held particles the 3D kernel gathers its inputs 8 slots at a time (transposed
// records): against the scalar reference, with one material and with two (per-pair
// constants), and spinning particles.
TEST(Threading, VectorisedGatherMatchesTheScalarReference) {
  for (Packing variant : {Packing::free_two_materials, Packing::free_one_material}) {
    Simulation<3> reference = dense_packing(1, true, false, variant);
    reference.run(200);
    for (int threads : {1, 2}) {
      Simulation<3> vectorised = dense_packing(threads, false, false, variant);
      vectorised.run(200);
      expect_same_run(reference, vectorised, 1e-9);
    }
    EXPECT_GT(reference.ledger().friction_heat, 0.0);  // the spins make the contacts slip
  }
}

// The hysteretic law (one history column of its own, plastic work) through the vector
// kernel against the scalar reference, on 1 and 2 threads; its plastic work becomes heat.
TEST(Threading, HystereticLawVectorisedMatchesTheScalarReference) {
  for (bool more_walls : {false, true}) {
    Simulation<3> reference = dense_packing(1, true, more_walls, Packing::hysteretic);
    reference.run(300);
    for (int threads : {1, 2}) {
      Simulation<3> vectorised = dense_packing(threads, false, more_walls, Packing::hysteretic);
      vectorised.run(300);
      expect_same_run(reference, vectorised, 1e-9);
      EXPECT_NEAR(vectorised.ledger().plastic_heat, reference.ledger().plastic_heat,
                  1e-9 * reference.ledger().plastic_heat);
    }
    EXPECT_GT(reference.ledger().plastic_heat, 0.0);
    EXPECT_EQ(reference.ledger().cold_work, 0.0);  // (routing: all of it becomes heat)
    EXPECT_LT(std::abs(reference.closure_error()), 1e-3 * reference.ledger().plastic_heat);
  }
}

TEST(Threading, AGivenThreadCountIsReproducible) {
  Simulation<3> a = dense_packing(2), b = dense_packing(2);
  a.run(100);
  b.run(100);
  expect_same_run(a, b, 0.0);
}

}  // namespace

namespace {

// A sphere whose centre is past a plane wall (overlap 1.2 R, as in a blow-up the health
// check reports): the vector wall kernel hands it to the scalar law, so both paths give the
// same finite force.
TEST(Threading, WallContactBeyondTheCentreTakesTheScalarLaw) {
  auto force_on = [](bool reference) {
    Simulation<3> sim;
    sim.materials.add(validation::make_material("iron", 1e8, 0.29, 7800, 0.5, 0.3));
    sim.materials.finalize(DampingModel::calibrated);
    const double r = 1e-3;
    sim.particles.add(Vec3{{0.0, 0.0, -0.2 * r}}, r, 0);  // centre 0.2 R below the floor
    sim.particles.v[0] = Vec3{{0.01, 0.0, -0.01}};
    Wall<3> floor;
    floor.point = Vec3{};
    floor.normal = Vec3{{0, 0, 1}};
    sim.walls.push_back(floor);
    sim.params.dt = 1e-8;
    sim.params.reference_pair_kernel = reference;
    sim.setup();
    sim.step();
    return sim.particles.f[0];
  };
  const Vec3 vec = force_on(false), ref = force_on(true);
  for (int d = 0; d < 3; ++d) {
    ASSERT_TRUE(std::isfinite(vec[d]));
    EXPECT_EQ(vec[d], ref[d]);  // the same scalar law on the same input
  }
  EXPECT_GT(vec[2], 0.0);  // pushed back up
}

// Two spheres slide on a plane floor (tangential spring and dashpot history with the wall)
// while, to the side and out of reach, three spheres near the floor fly up and out of its
// candidate list and a fourth comes down into it, so the list is rebuilt many times and the
// sliders' slots move (3 -> 0 -> 1 for the first). Each rebuild carries a slider's history
// to its new slot: the sliders see the same forces, step by step, as in a run of the two
// alone (whose list is never rebuilt), with either wall kernel.
TEST(Threading, WallHistoryFollowsItsParticleAcrossCandidateRebuilds) {
  const double r = 1e-3, skin = 1e-4;
  auto scene = [&](bool movers, bool reference) {
    Simulation<3> sim;
    sim.materials.add(validation::make_material("iron", 1e8, 0.29, 7800, 0.5, 0.3));
    sim.materials.finalize(DampingModel::calibrated);
    auto add = [&](double x, double z, Vec3 v) {
      const std::size_t p = sim.particles.add(Vec3{{x, 0.0, z}}, r, 0);
      sim.particles.v[p] = v;
    };
    if (movers) {
      // within R + skin of the floor (candidates), leaving at 5 m/s
      for (int m = 0; m < 3; ++m) add(5e-3 * m, r + 0.5 * skin, Vec3{{0, 0, 5.0}});
      add(15e-3, r + 1.8 * skin, Vec3{{0, 0, -2.0}});  // arriving (touches after ~450 steps)
    }
    add(20e-3, r - 1e-7, Vec3{{2e-4, 1e-4, -0.01}});  // the sliders, overlapping by 0.1 um
    add(25e-3, r - 1e-7, Vec3{{-1e-4, 2e-4, -0.01}});
    Wall<3> floor;
    floor.point = Vec3{};
    floor.normal = Vec3{{0, 0, 1}};
    sim.walls.push_back(floor);
    sim.params.dt = 2e-7;
    sim.params.gravity = Vec3{{0, 0, -9.81}};
    sim.params.skin = skin;
    sim.params.reference_pair_kernel = reference;
    sim.setup();
    return sim;
  };
  for (bool reference : {false, true}) {
    Simulation<3> full = scene(true, reference), alone = scene(false, reference);
    const std::size_t first = 4;  // the first slider in `full` (0 in `alone`)
    std::vector<long> slots_seen;
    for (int step = 0; step < 400; ++step) {
      full.step();
      alone.step();
      const auto& c = full.wall_candidates(0);
      const auto at = std::find(c.begin(), c.end(), first);
      ASSERT_NE(at, c.end()) << step;
      const long slot = at - c.begin();
      if (slots_seen.empty() || slots_seen.back() != slot) slots_seen.push_back(slot);
      ASSERT_EQ(full.walls[0].contacts, 2) << step;  // only the sliders touch
      for (std::size_t s = 0; s < 2; ++s) {
        const std::size_t i = first + s;
        const Vec3 f = full.particles.f[i], fa = alone.particles.f[s];
        const Vec3 t = full.particles.torque[i], ta = alone.particles.torque[s];
        const double f_scale = norm(fa), t_scale = norm(ta);
        ASSERT_GT(t_scale, 0.0) << step;  // the tangential force acts
        for (int d = 0; d < 3; ++d) {
          ASSERT_NEAR(f[d], fa[d], 1e-12 * f_scale) << "step " << step << " slider " << s;
          ASSERT_NEAR(t[d], ta[d], 1e-12 * t_scale) << "step " << step << " slider " << s;
        }
      }
    }
    EXPECT_EQ(alone.neighbor_list().builds(), 1);  // (setup's)
    EXPECT_GE(full.neighbor_list().builds(), 6);
    // the dashpot and spring terms of the history book the same dissipation
    const EnergyLedger lf = full.ledger(), la = alone.ledger();
    const double lost = la.dissipated + la.friction_heat + la.damping_heat;
    EXPECT_GT(lost, 0.0);
    EXPECT_NEAR(lf.dissipated + lf.friction_heat + lf.damping_heat, lost, 1e-9 * lost);
    EXPECT_NEAR(lf.mindlin_work, la.mindlin_work, 1e-9 * lost);
    EXPECT_EQ(slots_seen, (std::vector<long>{3, 0, 1}));  // the movers left, then one came
  }
}

}  // namespace
