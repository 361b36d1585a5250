#pragma once
// Materials (MODEL.md §2) and the precomputed pair table used inside the pair loop.
#include <optional>
#include <string>
#include <vector>

namespace tdem {

struct Material {
  std::string name;
  double density = 7800.0;          ///< rho [kg/m^3]
  double youngs_modulus = 2.0e11;   ///< E [Pa]
  double poisson_ratio = 0.29;      ///< nu [-], in (-1, 0.5)
  double restitution = 0.5;         ///< e [-], in (0, 1]
  double friction = 0.3;            ///< mu [-], >= 0
  double rolling_friction = 0.0;    ///< mu_r [-], >= 0
  double conductivity = 80.0;       ///< k [W/(m K)]
  double specific_heat = 450.0;     ///< c [J/(kg K)]
  double expansion = 0.0;           ///< alpha, linear thermal expansion [1/K]

  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
  /// thermal effusivity sqrt(k rho c) [J/(m^2 K s^0.5)], shares frictional heat
  double effusivity() const;
};

/// Optional per-pair overrides of e, mu and mu_r (MODEL.md §2).
struct PairOverride {
  int a = 0, b = 0;
  std::optional<double> restitution, friction, rolling_friction;
};

/// How the viscous damping coefficient follows from the restitution coefficient.
enum class DampingModel {
  calibrated,  ///< beta chosen so that a Hertz collision returns exactly e (default)
  liggghts     ///< beta = ln e / sqrt(ln^2 e + pi^2), as LIGGGHTS/EDEM (returns e only roughly)
};

/// Everything the contact law needs for one material pair, computed once.
struct PairParams {
  double e_star = 0.0;        ///< E* [Pa]
  double g_star = 0.0;        ///< G* [Pa]
  double beta = 0.0;          ///< damping ratio parameter [-], <= 0
  double friction = 0.0;      ///< mu [-]
  double rolling_friction = 0.0;  ///< mu_r [-]
  double conductivity = 0.0;  ///< k_ij = 2 k_i k_j / (k_i + k_j) [W/(m K)]
  double heat_share_i = 0.5;  ///< fraction of frictional heat that goes to the first body [-]
};

class MaterialTable {
 public:
  int add(const Material& m);  ///< returns the material id
  void set_override(const PairOverride& o);
  /// Builds the pair table; call after the last add/override.
  void finalize(DampingModel damping);

  int size() const { return static_cast<int>(m_materials.size()); }
  const Material& operator[](int id) const { return m_materials[id]; }
  Material& operator[](int id) { return m_materials[id]; }
  std::optional<int> find(const std::string& name) const;
  const PairParams& pair(int a, int b) const { return m_pairs[a * size() + b]; }

 private:
  std::vector<Material> m_materials;
  std::vector<PairOverride> m_overrides;
  std::vector<PairParams> m_pairs;
};

}  // namespace tdem
