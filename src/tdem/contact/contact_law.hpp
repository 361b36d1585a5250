#pragma once
// What every contact law shares: the lane (one contact as the law sees it, the same struct
// for the scalar reference path and for the vector loops of the pair kernel), the constants
// of a material pair, the keys a law declares, and the causes of dissipation.
//
// A contact law is one struct in one file under src/tdem/contact/ (law_hertz_mindlin.hpp,
// law_hooke_hysteresis.hpp), registered by one line in contact_laws.hpp. It owns the
// normal force, the contact radius, the tangential stiffness and damping, its stored normal
// energy, its plastic work and its own per-contact history; the tangential spring with its
// Coulomb limit, the heat and the bookkeeping are the kernel's and common to all laws
// (src/tdem/sim/pair_chunk.hpp). See docs/ARCHITECTURE.md, "Adding a contact law".
//
// The law's interface (checked by the ContactLaw concept below):
//   kName       the name of `contact_law = "..."` in [[material]] and [[material_pair]]
//   kConstants  how many constants per material pair it uses (<= kLawConstants)
//   kHistory    doubles of per-contact history the law keeps (<= kLawHistory), carried with
//               the contact across list rebuilds, walls and checkpoints like the spring
//   kKeys       its material keys (name, unit, range, default, how two materials combine)
//   invalid_keys(values, key)
//               a message when the keys' values (kKeys order, NaN: not given) do not go
//               together (and the key to name), else empty
//   constants(pair, values, law)
//               fills the law's constants of a material pair (law[0 .. kLawConstants))
//               from the pair's elastic constants and its keys' values
//   contact_radius(lane, constants)
//               from the overlap, R*, m* and the law's history: the contact radius a_c
//               (conduction and, through the law's s_t, the tangential spring use it) and
//               lane.aux, any scratch value normal() needs (the first vector loop)
//   kPlastic    whether the law does plastic work (false: the kernel books none)
//   normal(lane, constants, delta_dot, dt)
//               the normal force (elastic part, with its damping, never attractive), the
//               plastic work of this step and the new history (the second vector loop)
//   tangential_stiffness(a, constants)
//               the tangential stiffness s_t at contact radius a: the kernel keeps a, not
//               s_t, from one step to the next, and takes the previous step's s_t from it
//   tangential(lane, constants)
//               the tangential stiffness s_t and dashpot gamma_t from the contact radius
//               (and aux) of the lane (the third and fourth loops: recomputed there, which
//               is cheaper than carrying them through the chunk's buffer)
//   normal_energy(lane, constants)
//               the stored normal elastic energy from the lane's f_elastic and delta (and
//               the law's history) (the fourth loop)
//   collision_time(m_eff, r_eff, v0, constants)
//               the duration of a normal impact at speed v0 [s], for the time step
// Every function is branch-free arithmetic on doubles (lanes apart run it on finite values:
// overlap <= 0 gives a_c = 0), so GCC vectorises it; the scalar reference path runs the same
// code on one contact.
#include <array>
#include <concepts>
#include <limits>
#include <string_view>

#include "tdem/contact/law_limits.hpp"
#include "tdem/state/material.hpp"

namespace tdem {

/// Components of a spin: 3 in 3D, 1 (about z) in 2D.
template <int D>
inline constexpr int kSpinComponents = D == 3 ? 3 : 1;

/// Switches of the contact laws, fixed for a run.
struct ContactOptions {
  bool rolling_resistance = false;  ///< constant-torque rolling friction
  bool conduction = true;           ///< contact conduction H = 2 k a
  /// a_real / a_sim = (E_sim / E_real)^(1/3) when a softened E is used (1 = off)
  double contact_radius_factor = 1.0;
};

/// Constants of one material pair as the kernels use them: the law's own, and the
/// friction, conduction and heat sharing that every law shares.
struct PairConstants {
  double law[kLawConstants] = {};   ///< the law's (its constants())
  double friction = 0.0;            ///< mu [-]
  double conductance_factor = 0.0;  ///< H = conductance_factor a_c: 2 k_ij a_real / a [W/(m K)]
  double heat_share_i = 0.5;        ///< share of the dissipated heat that goes to i [-]
  double rolling_friction = 0.0;    ///< mu_r [-] (the reference kernel's rolling resistance)

  /// The kernels' constants of a material pair under the run's options.
  static PairConstants of(const PairParams& p, const ContactOptions& opt) {
    PairConstants q;
    for (int c = 0; c < kLawConstants; ++c) q.law[c] = p.law_constants[c];
    q.friction = p.friction;
    q.conductance_factor = opt.conduction ? 2.0 * p.conductivity * opt.contact_radius_factor : 0.0;
    q.heat_share_i = p.heat_share_i;
    q.rolling_friction = p.rolling_friction;
    return q;
  }
};

/// How a law key's value for a pair of materials follows from the two materials' values.
enum class KeyCombination {
  series,  ///< 2 a b / (a + b): two half-springs in series (equal values: that value)
  mean     ///< (a + b) / 2
};

/// A material key that a law declares.
struct LawKey {
  std::string_view name;    ///< TOML key in [[material]] / [[material_pair]]
  std::string_view unit;    ///< for messages and docs
  std::string_view symbol;  ///< for messages ("k1")
  double lo = 0.0;          ///< accepted range: lo < value (lo_open) or lo <= value
  bool lo_open = true;
  double hi = std::numeric_limits<double>::infinity();  ///< value <= hi
  /// default when no material sets it; NaN: required
  double fallback = std::numeric_limits<double>::quiet_NaN();
  KeyCombination combine = KeyCombination::series;
};

/// One contact as a law sees it, seen from i towards j: the inputs, the history (the
/// previous step's on entry, the new one on return), the stages' intermediate values and
/// the results. The kernel fills the inputs and the history, runs the stages, and reads
/// the results (pair_chunk.hpp).
template <int D>
struct PairLane {
  static constexpr int S = kSpinComponents<D>;
  // inputs
  double d[D];        ///< x_j - x_i [m]
  double v_rel[D];    ///< v_i - v_j [m/s]
  double w_lever[S];  ///< R_i w_i + R_j w_j [m/s]
  double r_i, r_j;    ///< radii [m]
  double m_num;       ///< m* = m_num / m_den [kg^2]
  double m_den;       ///< [kg]
  // history: the tangential spring (the kernel's) and the law's own
  double xi[D];                     ///< tangential spring [m]
  double a_old;                     ///< the contact radius of the previous step [m]
  double tangential_damping[D];     ///< [N]
  double normal_damping;            ///< [N]
  double law_history[kLawHistory];  ///< the law's (its kHistory first entries)
  // the geometry (pair_lane_geometry)
  double dist2;  ///< |d|^2 [m^2]: the pair touches when dist2 < (R_i + R_j)^2
  double n[D];   ///< unit normal from i to j [-]
  double delta;  ///< overlap [m]
  double r_eff;  ///< R* [m]
  double m_eff;  ///< m* [kg]
  // the law's contact radius (Law::contact_radius)
  double a_c;  ///< contact radius [m]: 0 when apart
  double aux;  ///< the law's scratch value from contact_radius to normal
  // the law's normal part (Law::normal)
  double f_n;        ///< normal force (repulsive > 0) [N]
  double f_elastic;  ///< its elastic part [N]
  double f_nd;       ///< its damping part [N]
  double plastic;    ///< plastic work of the normal force in this step [J]
  double s_t;        ///< tangential stiffness [N/m] (Law::tangential)
  double gamma_t;    ///< tangential dashpot [N s/m] (Law::tangential)
  double e_normal;   ///< stored normal elastic energy after the step [J] (Law::normal_energy)
  // the spring rotated and stretched (pair_lane_spring); the stretched spring is in xi
  double v_t[D];             ///< tangential velocity of the contact points [m/s]
  double damping_normal;     ///< normal dashpot work over the step [J]
  double spring_old_v;       ///< f_s,old . v_t [W]
  double spring_energy_old;  ///< [J]
  double damping_old_v;      ///< f_td,old . v_t [W]
  // the Coulomb cut-back (pair_lane_cutback), which pair_lane_friction applies
  double slide;  ///< 1 in gross slip, else 0
  double scale;  ///< min(1, f_max / |f|) of the force that is cut back [-]
  // results
  double force[D];        ///< force on i [N]
  double lever[S];        ///< n x f_t [N]: torque on i is R_i lever, on j R_j lever
  double conductance;     ///< H [W/K]
  double elastic;         ///< stored elastic energy [J]
  double slip_heat;       ///< [J]
  double damping_work;    ///< [J]
  double stiffness_work;  ///< [J]
  // what releasing the contact books if the pair has just come apart (from the entry
  // history; both 0 without history)
  double release_damping;    ///< [J]
  double release_stiffness;  ///< [J]
};

/// Compile-time check of a law's interface (see the file comment).
template <class L>
concept ContactLaw = requires(PairLane<3>& c3, PairLane<2>& c2, const PairConstants& q,
                              const PairParams& p, const double* values, double* law, int& key) {
  { L::kName } -> std::convertible_to<std::string_view>;
  { L::kHistory } -> std::convertible_to<int>;
  { L::kConstants } -> std::convertible_to<int>;
  L::kKeys;
  L::constants(p, values, law);
  { L::invalid_keys(values, key) } -> std::convertible_to<std::string_view>;
  L::contact_radius(c3, q);
  L::contact_radius(c2, q);
  { L::kPlastic } -> std::convertible_to<bool>;
  L::normal(c3, q, 0.0, 0.0);
  L::normal(c2, q, 0.0, 0.0);
  { L::tangential_stiffness(1.0, q) } -> std::convertible_to<double>;
  L::tangential(c3, q);
  L::tangential(c2, q);
  L::normal_energy(c3, q);
  L::normal_energy(c2, q);
  { L::collision_time(1.0, 1.0, 1.0, q) } -> std::convertible_to<double>;
}
&&(L::kHistory >= 0 && L::kHistory <= kLawHistory && L::kConstants <= kLawConstants &&
   L::kKeys.size() <= kLawKeys);

/// The routing table: the share of each cause of dissipation that becomes heat [-] (0 to
/// 1), fixed for a run. What does not become heat goes to the cause's own account
/// (Simulation::book_dissipation); the Mindlin spring's stiffness-change work is never heat.
struct HeatRouting {
  double slip = 1.0;     ///< Coulomb slip and rolling resistance ([thermal] frictional_heat)
  double damping = 0.0;  ///< viscous damping ([thermal] damping_heat)
  double plastic = 1.0;  ///< plastic work of the normal force
};

}  // namespace tdem
