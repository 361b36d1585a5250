// Unit checks of the contact law: Newton's third law for torques, the Coulomb bound, the
// restitution calibration and the 2D/3D agreement for in-plane motion.
#include <gtest/gtest.h>

#include <cmath>

#include "hertz_mindlin_oracle.hpp"
#include "tdem/contact/restitution.hpp"

namespace {

tdem::PairParams steel_pair(double restitution, double friction) {
  tdem::MaterialTable t;
  tdem::Material m;
  m.restitution = restitution;
  m.friction = friction;
  t.add(m);
  t.finalize(tdem::DampingModel::calibrated);
  return t.pair(0, 0);
}

TEST(Restitution, CalibrationInvertsTheCollisionIntegral) {
  for (double e : {0.05, 0.3, 0.5, 0.9, 0.99}) {
    const double beta = tdem::beta_calibrated(e);
    EXPECT_NEAR(tdem::restitution_of_beta(beta), e, 1e-8) << "e = " << e;
  }
  EXPECT_EQ(tdem::beta_calibrated(1.0), 0.0);
}

TEST(Restitution, LinearFormulaOverestimatesLowRestitution) {
  // the LIGGGHTS relation returns about 0.397 for e = 0.3 with Hertz contacts
  EXPECT_GT(tdem::restitution_of_beta(tdem::beta_linear_formula(0.3)), 0.38);
}

TEST(ContactLaw, ForceBoundedByCoulombAndTorquesFollowLeverArms) {
  const tdem::PairParams p = steel_pair(0.5, 0.3);
  tdem::ContactInput<3> in;
  in.n = tdem::Vec3{{1, 0, 0}};
  in.delta = 1e-6;
  in.r_i = 1e-3;
  in.r_j = 2e-3;
  in.r_eff = in.r_i * in.r_j / (in.r_i + in.r_j);
  in.m_eff = 1e-5;
  in.v_rel = tdem::Vec3{{0.1, 0.5, -0.2}};
  in.w_i = tdem::Vec3{{0, 0, 30}};
  in.w_j = tdem::Vec3{{10, 0, 0}};
  tdem::OracleHistory<3> h;
  const tdem::ContactOptions opt;
  for (int s = 0; s < 50; ++s) {
    const auto out = tdem::evaluate_contact(in, p, opt, h, 1e-7);
    const tdem::Vec3 f_t = out.force + out.normal_force * in.n;
    EXPECT_LE(tdem::norm(f_t), p.friction * out.normal_force * (1 + 1e-12));
    EXPECT_NEAR(tdem::dot(f_t, in.n), 0.0, 1e-12 * out.normal_force);
    // torque on j = (R_j / R_i) torque on i, both n x F_t
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(out.torque_j[d], out.torque_i[d] * in.r_j / in.r_i, 1e-15);
    EXPECT_GE(out.slip_heat, 0.0);
  }
}

TEST(ContactLaw, TwoDimensionalMatchesThreeDimensionalInPlane) {
  const tdem::PairParams p = steel_pair(0.6, 0.4);
  tdem::ContactInput<3> a;
  tdem::ContactInput<2> b;
  a.n = tdem::Vec3{{0.6, 0.8, 0}};
  b.n = tdem::Vec2{{0.6, 0.8}};
  a.delta = b.delta = 2e-6;
  a.r_i = b.r_i = 1e-3;
  a.r_j = b.r_j = 1.5e-3;
  a.r_eff = b.r_eff = 0.6e-3;
  a.m_eff = b.m_eff = 2e-5;
  a.v_rel = tdem::Vec3{{0.3, -0.1, 0}};
  b.v_rel = tdem::Vec2{{0.3, -0.1}};
  a.w_i = tdem::Vec3{{0, 0, 50}};
  b.w_i = 50;
  a.w_j = tdem::Vec3{{0, 0, -20}};
  b.w_j = -20;
  tdem::OracleHistory<3> ha;
  tdem::OracleHistory<2> hb;
  for (int s = 0; s < 20; ++s) {
    const auto oa = tdem::evaluate_contact(a, p, {}, ha, 1e-7);
    const auto ob = tdem::evaluate_contact(b, p, {}, hb, 1e-7);
    EXPECT_DOUBLE_EQ(oa.force[0], ob.force[0]);
    EXPECT_DOUBLE_EQ(oa.force[1], ob.force[1]);
    EXPECT_DOUBLE_EQ(oa.torque_i[2], ob.torque_i);
    EXPECT_DOUBLE_EQ(oa.slip_heat, ob.slip_heat);
  }
}

}  // namespace
