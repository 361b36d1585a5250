#pragma once
// Materials (docs/MODEL.md §2) and the precomputed pair table used inside the pair loop.
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tdem/contact/law_limits.hpp"

namespace tdem {

struct Material {
  std::string name;
  double density = 7800.0;         ///< rho [kg/m^3]
  double youngs_modulus = 2.0e11;  ///< E [Pa]
  double poisson_ratio = 0.29;     ///< nu [-], in (-1, 0.5)
  double restitution = 0.5;        ///< e [-], in (0, 1]
  double friction = 0.3;           ///< mu [-], >= 0
  double rolling_friction = 0.0;   ///< mu_r [-], >= 0
  double conductivity = 80.0;      ///< k [W/(m K)]
  double specific_heat = 450.0;    ///< c [J/(kg K)]
  double expansion = 0.0;          ///< alpha, linear thermal expansion [1/K]
  /// the contact law of contacts between particles of this material (an id of
  /// src/tdem/contact/contact_laws.hpp; 0 = hertz_mindlin)
  int contact_law = 0;
  /// the values of that law's keys, in the order of its kKeys (NaN: not given)
  std::array<double, kLawKeys> law_values = unset_law_values();

  static constexpr std::array<double, kLawKeys> unset_law_values() {
    std::array<double, kLawKeys> v{};
    v.fill(std::numeric_limits<double>::quiet_NaN());
    return v;
  }

  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
  /// thermal effusivity sqrt(k rho c) [J/(m^2 K s^0.5)], shares frictional heat
  double effusivity() const;
};

/// Optional per-pair overrides of e, mu and mu_r (docs/MODEL.md §2), and of the contact law
/// and its keys.
struct PairOverride {
  int a = 0, b = 0;
  std::optional<double> restitution, friction, rolling_friction;
  std::optional<int> contact_law;
  std::array<double, kLawKeys> law_values = Material::unset_law_values();  ///< NaN: not given
};

/// How the viscous damping coefficient follows from the restitution coefficient.
enum class DampingModel {
  calibrated,  ///< beta chosen so that a Hertz collision returns exactly e (default)
  liggghts     ///< beta = ln e / sqrt(ln^2 e + pi^2), as LIGGGHTS/EDEM (returns e only roughly)
};

/// Everything the contact law needs for one material pair, computed once.
struct PairParams {
  double e_star = 0.0;            ///< E* [Pa]
  double g_star = 0.0;            ///< G* [Pa]
  double beta = 0.0;              ///< damping ratio parameter [-], <= 0
  double friction = 0.0;          ///< mu [-]
  double rolling_friction = 0.0;  ///< mu_r [-]
  double conductivity = 0.0;      ///< k_ij = 2 k_i k_j / (k_i + k_j) [W/(m K)]
  double heat_share_i = 0.5;      ///< fraction of frictional heat that goes to the first body [-]
  int law = 0;                    ///< the pair's contact law (contact_laws.hpp)
  double law_constants[kLawConstants] = {};  ///< the law's constants of the pair
};

class MaterialTable {
 public:
  int add(const Material& m);  ///< returns the material id
  void set_override(const PairOverride& o);
  /// Builds the pair table; call after the last add/override. Throws std::invalid_argument
  /// for a pair whose materials use different laws and no override names one, or whose
  /// law lacks a required key (the scenario loader reports both with file and line first).
  void finalize(DampingModel damping);
  /// The one law of every pair, or -1 when the pairs use several.
  int single_law() const { return m_single_law; }

  int size() const { return static_cast<int>(m_materials.size()); }
  const Material& operator[](int id) const { return m_materials[id]; }
  Material& operator[](int id) { return m_materials[id]; }
  std::optional<int> find(const std::string& name) const;
  const PairParams& pair(int a, int b) const { return m_pairs[a * size() + b]; }

 private:
  std::vector<Material> m_materials;
  std::vector<PairOverride> m_overrides;
  /// The law of pair (a, b) and its constants, into p (after p's elastic constants).
  void resolve_law(int a, int b, PairParams& p) const;

  std::vector<PairParams> m_pairs;
  int m_single_law = 0;
};

}  // namespace tdem
