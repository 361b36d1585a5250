#include "tdem/state/material.hpp"

#include <cmath>
#include <stdexcept>

#include "tdem/contact/contact_laws.hpp"
#include "tdem/contact/restitution.hpp"

namespace tdem {

double Material::effusivity() const {
  return std::sqrt(conductivity * density * specific_heat);
}

int MaterialTable::add(const Material& m) {
  m_materials.push_back(m);
  return size() - 1;
}

void MaterialTable::set_override(const PairOverride& o) {
  m_overrides.push_back(o);
}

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
      resolve_law(a, b, p);
      m_pairs[a * n + b] = p;
    }
  }
  m_single_law = n > 0 ? m_pairs[0].law : 0;
  for (const PairParams& p : m_pairs)
    if (p.law != m_single_law) m_single_law = -1;
}

void MaterialTable::resolve_law(int a, int b, PairParams& p) const {
  const Material& A = m_materials[a];
  const Material& B = m_materials[b];
  const PairOverride* over = nullptr;
  for (const auto& o : m_overrides)
    if ((o.a == a && o.b == b) || (o.a == b && o.b == a)) over = &o;
  if (over && over->contact_law)
    p.law = *over->contact_law;
  else if (A.contact_law == B.contact_law)
    p.law = A.contact_law;
  else
    throw std::invalid_argument("materials \"" + A.name + "\" and \"" + B.name +
                                "\" use different contact laws and no [[material_pair]] names one");
  const LawInfo law = law_info(p.law);
  // each key: the pair's own value, else the materials' of this law (combined), else its
  // default
  std::array<double, kLawKeys> values = Material::unset_law_values();
  for (std::size_t k = 0; k < law.keys.size(); ++k) {
    const LawKey& key = law.keys[k];
    double v = over ? over->law_values[k] : NAN;
    if (std::isnan(v)) {
      const double va = A.contact_law == p.law ? A.law_values[k] : NAN;
      const double vb = B.contact_law == p.law ? B.law_values[k] : NAN;
      if (!std::isnan(va) && !std::isnan(vb))
        v = key.combine == KeyCombination::series ? 2.0 * va * vb / (va + vb) : 0.5 * (va + vb);
      else
        v = std::isnan(va) ? vb : va;
    }
    if (std::isnan(v)) v = key.fallback;
    if (std::isnan(v))
      throw std::invalid_argument("the pair of materials \"" + A.name + "\" and \"" + B.name +
                                  "\" (contact_law \"" + std::string(law.name) +
                                  "\") has no value of the required key " + std::string(key.name));
    values[k] = v;
  }
  with_law(p.law, [&]<class Law>() { Law::constants(p, values.data(), p.law_constants); });
}

}  // namespace tdem
