#pragma once
// The whole-run kernel tests (test_threading.cpp: threads and kernels in 3D;
// test_pair_kernel_2d.cpp: kernels in 2D): their scenes' common settings and walls, and two runs of
// the same scene compared to a relative tolerance `rel` (positions, velocities, spins and
// temperatures particle by particle, the energy ledger and the contact counts). The scales
// are those of the test scenes: lengths ~1 mm, speeds ~0.05 m/s, spins ~100 rad/s,
// temperatures ~700 K. The tests compare at rel = 1e-9: well above the round-off by which
// the scalar and vector kernels (or thread counts) differ after a few hundred steps, and far
// below what a wrong term in a kernel gives (each deliberately broken transpose or
// selection tried failed these tests).
#include <gtest/gtest.h>

#include <cmath>

#include "tdem/sim/simulation.hpp"

namespace tdem::test {

/// The settings the kernel tests' scenes share, then setup(): dt 2e-7 s, gravity along -y in 2D and
/// -z in 3D, skin 0.2 mm, damping heat on, `threads` engine threads, and the scalar reference
/// kernel or the vector one.
template <int D>
void finish_kernel_test_scene(Simulation<D>& sim, int threads, bool reference_kernel) {
  sim.params.dt = 2e-7;
  Vec<D> g{};
  g[D - 1] = -9.81;  // [m/s^2]
  sim.params.gravity = g;
  sim.params.skin = 2e-4;
  sim.params.damping_heat = true;
  sim.params.threads = threads;
  sim.params.reference_pair_kernel = reference_kernel;
  sim.setup();
}

/// Adds a plane wall through `point` with inward unit normal `normal` of `material`.
template <int D>
Wall<D>& add_plane_wall(Simulation<D>& sim, const Vec<D>& point, const Vec<D>& normal,
                        int material) {
  Wall<D> w;
  w.point = point;
  w.normal = normal;
  w.material = material;
  sim.walls.push_back(w);
  return sim.walls.back();
}

template <int D>
void expect_same_run(const Simulation<D>& a, const Simulation<D>& b, double rel) {
  const auto& pa = a.particles;
  const auto& pb = b.particles;
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    for (int d = 0; d < D; ++d) {
      ASSERT_NEAR(pa.x[i][d], pb.x[i][d], 1e-3 * rel) << i;
      ASSERT_NEAR(pa.v[i][d], pb.v[i][d], 0.05 * rel) << i;
    }
    if constexpr (D == 3) {
      for (int d = 0; d < 3; ++d) ASSERT_NEAR(pa.w[i][d], pb.w[i][d], 100.0 * rel) << i;
    } else {
      ASSERT_NEAR(pa.w[i], pb.w[i], 100.0 * rel) << i;
    }
    ASSERT_NEAR(pa.temperature[i], pb.temperature[i], 700.0 * rel) << i;
  }
  const EnergyLedger la = a.ledger(), lb = b.ledger();
  const double scale = std::abs(la.gravitational) + std::abs(la.elastic) + std::abs(la.kinetic);
  EXPECT_NEAR(la.kinetic, lb.kinetic, scale * rel);
  EXPECT_NEAR(la.elastic, lb.elastic, scale * rel);
  EXPECT_NEAR(la.heat_particles, lb.heat_particles, scale * rel);
  EXPECT_NEAR(la.heat_walls, lb.heat_walls, scale * rel);
  EXPECT_NEAR(la.dissipated, lb.dissipated, scale * rel);
  EXPECT_NEAR(la.friction_heat, lb.friction_heat, scale * rel);
  EXPECT_NEAR(la.damping_heat, lb.damping_heat, scale * rel);
  EXPECT_NEAR(la.mindlin_work, lb.mindlin_work, scale * rel);
  EXPECT_NEAR(a.closure_error(), b.closure_error(), scale * rel);
  EXPECT_EQ(a.stats().particle_contacts, b.stats().particle_contacts);
  EXPECT_EQ(a.stats().wall_contacts, b.stats().wall_contacts);
  // each wall's force, contacts and heat (with several threads, sums of the threads' parts)
  ASSERT_EQ(a.walls.size(), b.walls.size());
  for (std::size_t k = 0; k < a.walls.size(); ++k) {
    const Wall<D>&wa = a.walls[k], &wb = b.walls[k];
    EXPECT_EQ(wa.contacts, wb.contacts) << "wall " << k;
    const double f_scale = norm(wa.force) + norm(wb.force);
    for (int d = 0; d < D; ++d)
      EXPECT_NEAR(wa.force[d], wb.force[d], f_scale * rel) << "wall " << k;
    EXPECT_NEAR(wa.heat, wb.heat, (std::abs(wa.heat) + std::abs(wb.heat)) * rel) << "wall " << k;
  }
}

}  // namespace tdem::test
