// The 2D pair kernel's vector paths (the transposed gather without held particles, the
// transposed scatter into one-line accumulators, per-pair constants with two materials)
// against the scalar reference loop over evaluate_contact: a shaken, slightly compressed
// hexagonal packing of disks in a box of three walls runs the same to round-off, on 1 and
// 2 threads.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tdem/sim/simulation.hpp"
#include "tdem/validation/scenes.hpp"
#include "test_run_compare.hpp"

namespace {

using namespace tdem;

struct Variant {
  bool held;           // a few disks of the bottom row held (the scalar gather)
  bool two_materials;  // per-pair constants
};

Simulation<2> disk_packing(int threads, bool reference_kernel, Variant variant) {
  Simulation<2> sim;
  const int iron = sim.materials.add(validation::make_material("iron", 1e8, 0.29, 7800, 0.5, 0.3));
  const int steel = sim.materials.add(validation::make_material("steel", 2e8, 0.3, 7850, 0.6, 0.4));
  sim.materials.finalize(DampingModel::calibrated);
  const double d = 2.0e-3, r = 1.004e-3;  // neighbours 2 mm apart, 8 um overlap
  const int nx = 40, ny = 40;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 x{
          {(i + 0.5 * (j % 2)) * d + 1e-6 * u(rng), j * d * std::sqrt(3.0) / 2.0 + 1e-6 * u(rng)}};
      const int material = variant.two_materials && (i + j) % 3 == 0 ? steel : iron;
      const std::size_t p = sim.particles.add(x, r * (1.0 + 0.01 * u(rng)), material,
                                              300.0 + 400.0 * (j < 8) + 10.0 * u(rng));
      sim.particles.v[p] = Vec2{{0.05 * u(rng), 0.05 * u(rng)}};
      sim.particles.w[p] = 50.0 * u(rng);  // [rad/s]: the tangential law sees R w
      if (variant.held && j == 0 && i % 4 == 0) sim.particles.flags[p] |= kFixedMotion;
    }
  auto wall = [&](Vec2 point, Vec2 normal) { test::add_plane_wall(sim, point, normal, steel); };
  wall(Vec2{{-0.999e-3, 0}}, Vec2{{1, 0}});
  wall(Vec2{{(nx - 0.5) * d + 0.999e-3, 0}}, Vec2{{-1, 0}});
  wall(Vec2{{0, -0.999e-3}}, Vec2{{0, 1}});
  test::finish_kernel_test_scene(sim, threads, reference_kernel);
  return sim;
}

using test::expect_same_run;

TEST(PairKernel2d, VectorisedPathsMatchTheScalarReference) {
  for (Variant variant : {Variant{false, false}, Variant{false, true}, Variant{true, true}}) {
    SCOPED_TRACE(testing::Message()
                 << "held " << variant.held << ", two materials " << variant.two_materials);
    Simulation<2> reference = disk_packing(1, true, variant);
    ASSERT_GT(reference.stats().particle_contacts, 3000);  // of ~4,600 neighbour pairs
    reference.run(300);
    for (int threads : {1, 2}) {
      Simulation<2> vectorised = disk_packing(threads, false, variant);
      vectorised.run(300);
      expect_same_run(reference, vectorised, 1e-9);
    }
    // the run did something: the spins make contacts slip, the damping heats
    EXPECT_GT(reference.ledger().friction_heat, 0.0);
    EXPECT_GT(reference.ledger().damping_heat, 0.0);
  }
}

}  // namespace
