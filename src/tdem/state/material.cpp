#include "tdem/state/material.hpp"

#include <cmath>

#include "tdem/contact/restitution.hpp"

namespace tdem {

double Material::effusivity() const { return std::sqrt(conductivity * density * specific_heat); }

int MaterialTable::add(const Material& m) {
  m_materials.push_back(m);
  return size() - 1;
}

void MaterialTable::set_override(const PairOverride& o) { m_overrides.push_back(o); }

std::optional<int> MaterialTable::find(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (m_materials[i].name == name) return i;
  return std::nullopt;
}

void MaterialTable::finalize(DampingModel damping) {
  const int n = size();
  m_pairs.assign(n * n, PairParams{});
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const Material& A = m_materials[a];
      const Material& B = m_materials[b];
      PairParams p;
      p.e_star = 1.0 / ((1.0 - A.poisson_ratio * A.poisson_ratio) / A.youngs_modulus +
                        (1.0 - B.poisson_ratio * B.poisson_ratio) / B.youngs_modulus);
      p.g_star = 1.0 / (2.0 * (2.0 - A.poisson_ratio) * (1.0 + A.poisson_ratio) / A.youngs_modulus +
                        2.0 * (2.0 - B.poisson_ratio) * (1.0 + B.poisson_ratio) / B.youngs_modulus);
      // Pair values default to the mean of the two materials (equal materials: their value).
      double e = 0.5 * (A.restitution + B.restitution);
      p.friction = 0.5 * (A.friction + B.friction);
      p.rolling_friction = 0.5 * (A.rolling_friction + B.rolling_friction);
      for (const auto& o : m_overrides) {
        if ((o.a == a && o.b == b) || (o.a == b && o.b == a)) {
          if (o.restitution) e = *o.restitution;
          if (o.friction) p.friction = *o.friction;
          if (o.rolling_friction) p.rolling_friction = *o.rolling_friction;
        }
      }
      p.beta = damping == DampingModel::calibrated ? beta_calibrated(e) : beta_linear_formula(e);
      const double ksum = A.conductivity + B.conductivity;
      p.conductivity = ksum > 0.0 ? 2.0 * A.conductivity * B.conductivity / ksum : 0.0;
      const double ea = A.effusivity(), eb = B.effusivity();
      p.heat_share_i = (ea + eb) > 0.0 ? ea / (ea + eb) : 0.5;
      m_pairs[a * n + b] = p;
    }
  }
}

}  // namespace tdem
