// The engine's law `hertz_mindlin` as its vector loops run it (evaluate_lane,
// src/tdem/sim/pair_chunk.hpp, with law_hertz_mindlin.hpp) against the independent textbook
// oracle evaluate_contact (hertz_mindlin_oracle.hpp), contact by contact, to round-off:
// random contacts in stick and in gross slip, with and without history, one material and
// two, 2D and 3D; and what it books for a contact that opens against the oracle's
// release_contact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "hertz_mindlin_oracle.hpp"
#include "tdem/contact/law_hertz_mindlin.hpp"
#include "tdem/sim/pair_chunk.hpp"
#include "tdem/validation/scenes.hpp"

namespace {

using namespace tdem;

/// |a - b| within 1e-11 of the larger of |a|, |b| and `scale`.
void expect_close(double a, double b, double scale, const char* what, int l) {
  const double tol = 1e-11 * std::max({std::abs(a), std::abs(b), scale});
  EXPECT_NEAR(a, b, tol) << what << " of pair " << l;
}

template <int D>
void compare_with_reference(bool per_pair, double friction, unsigned seed) {
  MaterialTable materials;
  materials.add(validation::make_material("soft", 1e8, 0.29, 7800, 0.5, friction));
  materials.add(validation::make_material("hard", 2e9, 0.3, 7850, 0.7, 2.0 * friction));
  materials.finalize(DampingModel::calibrated);
  ContactOptions opt;
  opt.contact_radius_factor = 1.3;
  const double dt = 1e-6;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);

  const int count = kPairChunk - 3;
  std::vector<PairLane<D>> lanes(count);
  std::vector<ContactInput<D>> in(count);
  std::vector<OracleHistory<D>> hist(count);
  std::vector<int> mat_j(count);
  int slipping = 0, sticking = 0;
  for (int l = 0; l < count; ++l) {
    ContactInput<D>& x = in[l];
    Vec<D> d;
    for (int a = 0; a < D; ++a) d[a] = u(rng);
    const double r_i = 4e-4 + 2e-4 * u01(rng), r_j = 4e-4 + 2e-4 * u01(rng);
    const double delta = (0.1 + 3.0 * u01(rng)) * 1e-6;
    const double dist = r_i + r_j - delta;
    d *= dist / norm(d);
    const double m_i = 1e-6 * (1.0 + u01(rng)), m_j = 1e-6 * (1.0 + u01(rng));
    for (int a = 0; a < D; ++a) x.v_rel[a] = 0.05 * u(rng);
    if constexpr (D == 3) {
      for (int a = 0; a < 3; ++a) {
        x.w_i[a] = 50.0 * u(rng);
        x.w_j[a] = 50.0 * u(rng);
      }
    } else {
      x.w_i = 50.0 * u(rng);
      x.w_j = 50.0 * u(rng);
    }
    x.n = d / dist;
    x.delta = r_i + r_j - dist;
    x.r_i = r_i;
    x.r_j = r_j;
    x.r_eff = r_i * r_j / (r_i + r_j);
    x.m_eff = m_i * m_j / (m_i + m_j);
    // history: none, a small spring (stick) or a long one (slip), not quite tangential
    OracleHistory<D>& h = hist[l];
    const int kind = l % 3;
    if (kind > 0) {
      const double len = kind == 1 ? 1e-9 : 1e-6;
      for (int a = 0; a < D; ++a) {
        h.xi[a] = len * u(rng);
        h.tangential_damping[a] = 1e-4 * u(rng);
      }
      // the engine keeps the contact radius a of the previous step; s_t = 8 G* a
      h.stiffness = 8.0 * materials.pair(0, per_pair ? l % 2 : 0).g_star * 1e-5 * (1.0 + u01(rng));
      h.normal_damping = 1e-3 * u(rng);
    }
    mat_j[l] = per_pair ? l % 2 : 0;
    // the lane's copy
    PairLane<D>& c = lanes[l];
    for (int a = 0; a < D; ++a) {
      c.d[a] = d[a];
      c.v_rel[a] = x.v_rel[a];
      c.xi[a] = h.xi[a];
      c.tangential_damping[a] = h.tangential_damping[a];
    }
    c.r_i = r_i;
    c.r_j = r_j;
    c.m_num = m_i * m_j;
    c.m_den = m_i + m_j;
    const Spin<D> w_lever = r_i * x.w_i + r_j * x.w_j;
    if constexpr (D == 3) {
      for (int a = 0; a < 3; ++a) c.w_lever[a] = w_lever[a];
    } else {
      c.w_lever[0] = w_lever;
    }
    c.a_old = h.stiffness / (8.0 * materials.pair(0, mat_j[l]).g_star);
    c.normal_damping = h.normal_damping;
  }
  // the lanes as the engine's vector loop runs them
#pragma omp simd
  for (int l = 0; l < count; ++l)
    evaluate_lane<HertzMindlinLaw, D>(lanes[l], PairConstants::of(materials.pair(0, mat_j[l]), opt),
                                      dt);

  for (int l = 0; l < count; ++l) {
    const PairParams& pp = materials.pair(0, mat_j[l]);
    // what release_contact would book, from the entry history
    {
      OracleHistory<D> h0 = hist[l];
      double damping = 0.0, stiffness = 0.0;
      release_contact(in[l], h0, dt, damping, stiffness);
      const double scale = hist[l].spring_energy() + 1e-30;
      expect_close(lanes[l].release_damping, damping, std::abs(damping) + scale, "release damping",
                   l);
      expect_close(lanes[l].release_stiffness, stiffness, std::abs(stiffness) + scale,
                   "release stiffness", l);
      if (l % 3 == 0) {  // no history: releasing books nothing
        EXPECT_EQ(lanes[l].release_damping, 0.0);
        EXPECT_EQ(lanes[l].release_stiffness, 0.0);
      }
    }
    const ContactOutput<D> out = evaluate_contact(in[l], pp, opt, hist[l], dt);
    const OracleHistory<D>& h = hist[l];
    (out.slip_heat != 0.0 ? slipping : sticking) += 1;
    const double f_scale = out.normal_force;
    for (int a = 0; a < D; ++a) {
      expect_close(lanes[l].force[a], out.force[a], f_scale, "force", l);
      expect_close(lanes[l].xi[a], h.xi[a], norm(h.xi), "spring", l);
      expect_close(lanes[l].tangential_damping[a], h.tangential_damping[a], f_scale,
                   "tangential damping", l);
    }
    const double lever_scale = f_scale;
    if constexpr (D == 3) {
      for (int a = 0; a < 3; ++a) {
        expect_close(in[l].r_i * lanes[l].lever[a], out.torque_i[a], in[l].r_i * lever_scale,
                     "torque i", l);
        expect_close(in[l].r_j * lanes[l].lever[a], out.torque_j[a], in[l].r_j * lever_scale,
                     "torque j", l);
      }
    } else {
      expect_close(in[l].r_i * lanes[l].lever[0], out.torque_i, in[l].r_i * lever_scale, "torque i",
                   l);
      expect_close(in[l].r_j * lanes[l].lever[0], out.torque_j, in[l].r_j * lever_scale, "torque j",
                   l);
    }
    expect_close(8.0 * pp.g_star * lanes[l].a_old, h.stiffness, 0.0, "stiffness", l);
    expect_close(lanes[l].normal_damping, h.normal_damping, f_scale, "normal damping", l);
    expect_close(lanes[l].delta, in[l].delta, 0.0, "overlap", l);
    expect_close(lanes[l].conductance, out.conductance, 0.0, "conductance", l);
    // energies: terms of order F v dt and F delta cancel in part
    const double e_scale = f_scale * (0.1 * dt + in[l].delta);
    expect_close(lanes[l].elastic, out.elastic_energy, e_scale, "elastic energy", l);
    expect_close(lanes[l].slip_heat, out.slip_heat, e_scale, "slip heat", l);
    expect_close(lanes[l].damping_work, out.damping_work, e_scale, "damping work", l);
    expect_close(lanes[l].stiffness_work, out.stiffness_work, e_scale, "stiffness work", l);
  }
  if (friction > 0.0) {
    EXPECT_GT(slipping, 5);
    EXPECT_GT(sticking, 5);
  }
}

TEST(PairChunk, MatchesEvaluateContact3D) {
  compare_with_reference<3>(false, 0.3, 1);
}
TEST(PairChunk, MatchesEvaluateContact3DPerPairMaterials) {
  compare_with_reference<3>(true, 0.3, 2);
}
TEST(PairChunk, MatchesEvaluateContact3DFrictionless) {
  compare_with_reference<3>(false, 0.0, 3);
}
TEST(PairChunk, MatchesEvaluateContact2D) {
  compare_with_reference<2>(false, 0.3, 4);
}
TEST(PairChunk, MatchesEvaluateContact2DPerPairMaterials) {
  compare_with_reference<2>(true, 0.3, 5);
}

}  // namespace
