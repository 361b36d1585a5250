// The contact-law interface (src/tdem/contact/contact_law.hpp): a law defined here, in this
// file only, runs through the engine's real kernels (the vector loops of evaluate_slots and
// the scalar evaluate_lane) and gives its analytic force; the hysteretic law's loading,
// unloading and reloading branches and its plastic work, contact by contact; the registry
// and the material table's pair laws.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "tdem/contact/contact_laws.hpp"
#include "tdem/sim/pair_chunk.hpp"
#include "tdem/validation/scenes.hpp"

namespace {

using namespace tdem;

/// A test-only law: a linear spring F = k delta with a constant tangential stiffness, no
/// damping, no history. Nothing outside this struct knows it.
struct LinearSpringLaw {
  static constexpr std::string_view kName = "linear_spring_test";
  static constexpr int kConstants = 2;
  static constexpr int kHistory = 0;
  static constexpr bool kPlastic = false;
  static constexpr std::array<LawKey, 0> kKeys{};
  static std::string_view invalid_keys(const double*, int&) { return {}; }
  static void constants(const PairParams&, const double*, double* law) {
    law[0] = 2e4;  // k [N/m]
    law[1] = 5e3;  // k_t [N/m]
  }
  template <int D>
  static void contact_radius(PairLane<D>& c, const PairConstants&) {
    c.a_c = std::sqrt(std::max(c.r_eff * c.delta, 0.0));
    c.aux = 0.0;
  }
  template <int D>
  static void normal(PairLane<D>& c, const PairConstants& q, double, double) {
    c.f_elastic = q.law[0] * std::max(c.delta, 0.0);
    c.f_n = c.f_elastic;
    c.f_nd = 0.0;
    c.plastic = 0.0;
  }
  static double tangential_stiffness(double, const PairConstants& q) { return q.law[1]; }
  template <int D>
  static void tangential(PairLane<D>& c, const PairConstants& q) {
    c.s_t = q.law[1];
    c.gamma_t = 0.0;
  }
  template <int D>
  static void normal_energy(PairLane<D>& c, const PairConstants& q) {
    c.e_normal = 0.5 * c.f_elastic * c.f_elastic / q.law[0];
  }
  static double collision_time(double m_eff, double, double, const PairConstants& q) {
    return std::acos(-1.0) * std::sqrt(m_eff / q.law[0]);
  }
};
static_assert(ContactLaw<LinearSpringLaw>);

/// Pair l of a chunk: two spheres of 1 mm along a direction of the plane, overlap
/// (l + 1) 1e-7 m (the last one apart), sliding tangentially.
template <int D>
void fill_chunk(PairBlock<D>& blk, int count) {
  for (int l = 0; l < count; ++l) {
    const double ri = 1e-3, rj = 1e-3, phi = 0.1 * l;
    const double delta = l + 1 < count ? (l + 1) * 1e-7 : -1e-7;
    const double dist = ri + rj - delta;
    for (int a = 0; a < D; ++a) blk.d[a][l] = blk.v_rel[a][l] = 0.0;
    blk.d[0][l] = dist * std::cos(phi);
    blk.d[1][l] = dist * std::sin(phi);
    blk.v_rel[0][l] = -0.01 * std::sin(phi);  // tangential
    blk.v_rel[1][l] = 0.01 * std::cos(phi);
    for (int s = 0; s < kSpinComponents<D>; ++s) blk.w_lever[s][l] = 0.0;
    blk.r_i[l] = ri;
    blk.r_j[l] = rj;
    blk.m_num[l] = 1e-10;  // m* = 1e-5 kg
    blk.m_den[l] = 1e-5;
    blk.temperature_drop[l] = 10.0;
  }
}

template <int D>
void check_test_law_through_the_kernels() {
  constexpr int count = 40;
  auto blk = std::make_unique<PairBlock<D>>();
  fill_chunk(*blk, count);
  ContactHistoryColumns<D> history;
  history.set_law_columns(LinearSpringLaw::kHistory);
  history.assign_empty(count);
  PairSlots<D> slots{};
  slots.use_history(history);
  PairConstants q;
  LinearSpringLaw::constants(PairParams{}, nullptr, q.law);
  q.friction = 0.5;
  q.conductance_factor = 160.0;  // 2 k with k = 80 W/(m K)
  const double dt = 1e-6;
  // the vector kernel, over the chunk
  evaluate_slots<LinearSpringLaw, D, false>(slots, 0, count, q, HeatRouting{}, dt, *blk);
  for (int l = 0; l < count; ++l) {
    const bool touching = l + 1 < count;
    const double delta = touching ? (l + 1) * 1e-7 : 0.0;
    const double phi = 0.1 * l;
    // on i: -k delta n, and the spring's first step -k_t v_t dt (stick) along
    // t = (-sin phi, cos phi), the direction of i's motion relative to j
    const double f_n = 2e4 * delta;
    const double f_t = touching ? std::min(5e3 * 0.01 * dt, 0.5 * f_n) : 0.0;
    EXPECT_NEAR(blk->force[0][l], -f_n * std::cos(phi) + f_t * std::sin(phi), 1e-9 * f_n + 1e-15)
        << l;
    EXPECT_NEAR(blk->force[1][l], -f_n * std::sin(phi) - f_t * std::cos(phi), 1e-9 * f_n + 1e-15)
        << l;
    const double a = std::sqrt(0.5e-3 * delta);
    EXPECT_NEAR(blk->conductance[l], 160.0 * a, 1e-12 * 160.0 * a) << l;
    EXPECT_NEAR(history.contact_radius()[l], a, 1e-12 * a) << l;  // (kept; 0 apart)
    EXPECT_NEAR(blk->heat_flow[l], 1600.0 * a, 1e-12 * 1600.0 * a) << l;
    EXPECT_NEAR(blk->elastic[l], 0.5 * f_n * delta + 0.5 * f_t * f_t / 5e3, 1e-9 * f_n * delta)
        << l;
    // the scalar reference path: the same stages on one contact
    PairLane<D> c{};
    for (int k = 0; k < D; ++k) {
      c.d[k] = blk->d[k][l];
      c.v_rel[k] = blk->v_rel[k][l];
    }
    c.r_i = blk->r_i[l];
    c.r_j = blk->r_j[l];
    c.m_num = blk->m_num[l];
    c.m_den = blk->m_den[l];
    evaluate_lane<LinearSpringLaw, D>(c, q, dt);
    if (touching) {
      for (int k = 0; k < D; ++k) EXPECT_NEAR(c.force[k], blk->force[k][l], 1e-12 * f_n) << l;
      EXPECT_NEAR(c.elastic, blk->elastic[l], 1e-12 * blk->elastic[l]) << l;
    }
  }
}

TEST(ContactLaws, ALawDefinedInOneFileRunsThroughTheKernels3D) {
  check_test_law_through_the_kernels<3>();
}
TEST(ContactLaws, ALawDefinedInOneFileRunsThroughTheKernels2D) {
  check_test_law_through_the_kernels<2>();
}

/// One hysteretic contact of two spheres driven through overlaps delta[0..n) (normal only).
struct HystereticPath {
  std::vector<double> force, plastic, energy;
};
HystereticPath drive_hysteretic(const std::vector<double>& overlaps, double k1, double k2) {
  const double values[kLawKeys] = {k1, k2, -1.0, NAN, NAN, NAN};
  PairConstants q;
  HookeHysteresisLaw::constants(PairParams{}, values, q.law);
  q.friction = 0.0;
  HystereticPath out;
  double history = 0.0;
  for (double delta : overlaps) {
    PairLane<3> c{};
    c.d[0] = 2e-3 - delta;
    c.r_i = c.r_j = 1e-3;
    c.m_num = 1e-10;
    c.m_den = 1e-5;
    c.law_history[0] = history;
    evaluate_lane<HookeHysteresisLaw, 3>(c, q, 1e-7);
    history = c.law_history[0];
    out.force.push_back(c.f_n);
    out.plastic.push_back(c.plastic);
    out.energy.push_back(c.elastic);
  }
  return out;
}

TEST(ContactLaws, HysteresisLoadsOnK1AndUnloadsOnK2) {
  const double k1 = 1e5, k2 = 4e5;  // delta_0 = (1 - k1/k2) delta_max = 0.75 delta_max
  const std::vector<double> path = {1e-6, 2e-6, 1.9e-6, 1.6e-6, 1.4e-6, 1.9e-6, 2e-6, 3e-6};
  const HystereticPath r = drive_hysteretic(path, k1, k2);
  const double d0 = 0.75 * 2e-6;
  EXPECT_NEAR(r.force[0], k1 * 1e-6, 1e-12);           // loading
  EXPECT_NEAR(r.force[1], k1 * 2e-6, 1e-12);           // loading to delta_max = 2 um
  EXPECT_NEAR(r.force[2], k2 * (1.9e-6 - d0), 1e-12);  // unloading on k2
  EXPECT_NEAR(r.force[3], k2 * (1.6e-6 - d0), 1e-12);
  EXPECT_EQ(r.force[4], 0.0);                          // below delta_0: no force
  EXPECT_NEAR(r.force[5], k2 * (1.9e-6 - d0), 1e-12);  // reloading on the same line
  EXPECT_NEAR(r.force[6], k1 * 2e-6, 1e-12);           // back on k1 at delta_max
  EXPECT_NEAR(r.force[7], k1 * 3e-6, 1e-12);           // loading further
  // plastic work only while delta_max grows (the overlap comes from a centre distance of
  // 2 mm: round-off of 1e-19 m); the total is k1 dmax^2 (1 - k1/k2) / 2
  EXPECT_EQ(r.plastic[2] + r.plastic[3] + r.plastic[4] + r.plastic[5], 0.0);
  EXPECT_LT(r.plastic[6], 1e-9 * r.plastic[1]);
  double total = 0.0;
  for (double w : r.plastic) total += w;
  EXPECT_NEAR(total, 0.5 * k1 * 3e-6 * 3e-6 * 0.75, 1e-9 * total);
  // stored energy on the unloading line: k2 (delta - delta_0)^2 / 2
  EXPECT_NEAR(r.energy[2], 0.5 * k2 * (1.9e-6 - d0) * (1.9e-6 - d0), 1e-9 * r.energy[2]);
}

TEST(ContactLaws, RegistryFindsEveryLawByName) {
  EXPECT_EQ(find_law("hertz_mindlin"), 0);
  EXPECT_EQ(find_law("hooke_hysteresis"), 1);
  EXPECT_FALSE(find_law("hooke"));
  EXPECT_EQ(law_names(), "\"hertz_mindlin\", \"hooke_hysteresis\"");
  EXPECT_EQ(law_info(1).history, 1);
  EXPECT_EQ(law_info(1).keys.size(), 3u);
}

Material hysteretic(const std::string& name, double k1, double k2) {
  Material m = validation::make_material(name, 2e11, 0.3, 7800.0, 0.5, 0.3);
  m.contact_law = 1;
  m.law_values[0] = k1;
  m.law_values[1] = k2;
  return m;
}

TEST(ContactLaws, MaterialTableGivesEachPairItsLawAndCombinedKeys) {
  MaterialTable t;
  t.add(hysteretic("a", 1e5, 4e5));
  t.add(hysteretic("b", 3e5, 6e5));
  t.finalize(DampingModel::calibrated);
  EXPECT_EQ(t.single_law(), 1);
  const PairParams& ab = t.pair(0, 1);
  EXPECT_EQ(ab.law, 1);
  // two half-springs in series: 2 k_a k_b / (k_a + k_b)
  EXPECT_DOUBLE_EQ(ab.law_constants[HookeHysteresisLaw::kCk1], 2.0 * 1e5 * 3e5 / 4e5);
  EXPECT_DOUBLE_EQ(ab.law_constants[HookeHysteresisLaw::kCk2], 2.0 * 4e5 * 6e5 / 1e6);
  EXPECT_DOUBLE_EQ(t.pair(0, 0).law_constants[HookeHysteresisLaw::kCkt], 2.0 / 7.0 * 1e5);
  // a Hertz material beside them: the mixed pair needs an override
  MaterialTable mixed;
  mixed.add(hysteretic("a", 1e5, 4e5));
  mixed.add(validation::make_material("h", 2e11, 0.3, 7800.0, 0.5, 0.3));
  EXPECT_THROW(mixed.finalize(DampingModel::calibrated), std::invalid_argument);
  PairOverride o;
  o.a = 0;
  o.b = 1;
  o.contact_law = 1;
  mixed.set_override(o);
  mixed.finalize(DampingModel::calibrated);
  EXPECT_EQ(mixed.single_law(), -1);
  EXPECT_EQ(mixed.pair(1, 0).law, 1);
  EXPECT_EQ(mixed.pair(1, 1).law, 0);
  // (the Hertz material gives no k: the pair takes the hysteretic one's)
  EXPECT_DOUBLE_EQ(mixed.pair(0, 1).law_constants[HookeHysteresisLaw::kCk1], 1e5);
}

}  // namespace
