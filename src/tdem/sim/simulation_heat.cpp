// The heat equation's right-hand side on the contact network of the last force evaluation,
// as one list of terms (visit_heat_terms, docs/MODEL.md §4): each list slot's contact
// conduction, each wall candidate's exchange by its wall's thermal condition. The readers of
// the frozen network take it from there: the explicit stability limit
// (thermal_step_limit), the walls' share of a thermal step (exchange_wall_heat), the heat
// rates of the thermal sub-steps (conduction_rates_from_graph) and the relaxation stage's
// conductance graph (conductance_graph). The coupled step's kernels compute the same terms
// fused with the forces (simulation_pairs.cpp, simulation_walls.cpp); generated heat reaches
// the particles as pending heat in the first thermal (sub-)step after it was made.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "tdem/sim/simulation.hpp"

namespace tdem {

template <int D>
template <class Terms>
void Simulation<D>::visit_heat_terms(Terms&& terms, bool contacts) const {
  if (contacts) {
    const auto& offsets = m_list.offsets();
    const auto& partners = m_list.partners();
    const SlotConductance h = slot_conductance();  // per slot [W/K]
    const std::size_t rows = std::min(particles.size(), offsets.empty() ? 0 : offsets.size() - 1);
    for (std::size_t i = 0; i < rows; ++i)
      for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k)
        terms.contact(static_cast<std::uint32_t>(i), partners[k], h(i, partners[k], k));
  }
  // walls, over each one's candidate slots (particle c[s]); none before setup
  for (std::size_t k = 0; k < std::min(walls.size(), m_wall_candidates.size()); ++k) {
    const Wall<D>& w = walls[k];
    const std::uint32_t* c = m_wall_candidates[k].data();
    const std::size_t n_slots = m_wall_candidates[k].size();
    if (w.thermal == WallThermal::fixed_temperature) {
      const double* g = m_wall_conductance[k].data();
      for (std::size_t s = 0; s < n_slots; ++s) terms.reservoir(c[s], k, g[s], w.temperature);
    } else if (w.thermal == WallThermal::heat_flux) {
      const double* q = m_wall_flux[k].data();
      for (std::size_t s = 0; s < n_slots; ++s) terms.source(c[s], k, q[s]);
    }
  }
}

template <int D>
typename Simulation<D>::SlotConductance Simulation<D>::slot_conductance() const {
  const int n_mat = materials.size();
  SlotConductance h{m_list.history().contact_radius(), particles.material.data(), {}, n_mat};
  h.factor.resize(static_cast<std::size_t>(n_mat) * n_mat);
  for (int a = 0; a < n_mat; ++a)    // (from the materials: after a restore no evaluation has
    for (int b = 0; b < n_mat; ++b)  // filled the kernels' pair table)
      h.factor[a * n_mat + b] = pair_constants(a, b).conductance_factor;
  return h;
}

namespace {

/// A visitor's defaults: terms it does not use.
struct IgnoreHeatTerms {
  void contact(std::uint32_t, std::uint32_t, double) const {}
  void reservoir(std::uint32_t, std::size_t, double, double) const {}
  void source(std::uint32_t, std::size_t, double) const {}
};

}  // namespace

template <int D>
double Simulation<D>::thermal_step_limit() const {
  if (m_limit_evaluation == m_evaluations) return m_limit_cache;
  const auto& p = particles;
  const std::size_t n = p.size();
  std::vector<double>& sum = m_limit_sums;  // sum_j H_ij per particle [W/K]
  sum.assign(n, 0.0);
  struct Sums : IgnoreHeatTerms {
    double* sum;
    void contact(std::uint32_t i, std::uint32_t j, double h) const {
      sum[i] += h;
      sum[j] += h;
    }
    void reservoir(std::uint32_t i, std::size_t, double h, double) const { sum[i] += h; }
  };
  visit_heat_terms(Sums{{}, sum.data()});
  double limit = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i)
    if (sum[i] > 0.0) limit = std::min(limit, p.heat_capacity[i] / sum[i]);
  m_limit_cache = limit;
  m_limit_evaluation = m_evaluations;
  return limit;
}

template <int D>
void Simulation<D>::exchange_wall_heat(double h) {
  // (one thread: a wall has a surface's worth of candidates, too few for a parallel region)
  struct Exchange : IgnoreHeatTerms {
    const double* temperature;
    double h;      // [s]
    double* heat;  // per wall [J]
    void reservoir(std::uint32_t i, std::size_t k, double g, double t_wall) const {
      heat[k] += h * g * (temperature[i] - t_wall);
    }
    void source(std::uint32_t, std::size_t k, double q) const { heat[k] -= h * q; }
  };
  std::vector<double> heat(walls.size(), 0.0);
  visit_heat_terms(Exchange{{}, particles.temperature.data(), h, heat.data()}, false);
  for (std::size_t k = 0; k < walls.size(); ++k) walls[k].heat += heat[k];
}

template <int D>
void Simulation<D>::conduction_rates_from_graph() {
  auto& p = particles;
  std::fill(p.heat_rate.begin(), p.heat_rate.end(), 0.0);
  struct Rates {
    const double* temperature;
    double* rate;  // [W]
    void contact(std::uint32_t i, std::uint32_t j, double h) const {
      const double q = h * (temperature[i] - temperature[j]);  // i -> j
      rate[i] -= q;
      rate[j] += q;
    }
    void reservoir(std::uint32_t i, std::size_t, double g, double t_wall) const {
      rate[i] -= g * (temperature[i] - t_wall);
    }
    void source(std::uint32_t i, std::size_t, double q) const { rate[i] += q; }
  };
  visit_heat_terms(Rates{p.temperature.data(), p.heat_rate.data()});
}

template <int D>
ConductanceGraph Simulation<D>::conductance_graph() const {
  const auto& p = particles;
  const std::size_t n = p.size();
  ConductanceGraph g;
  g.heat_capacity = p.heat_capacity;
  g.boundary_conductance.assign(n, 0.0);
  g.boundary_heat.assign(n, 0.0);
  g.source.assign(n, 0.0);
  g.fixed.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) g.fixed[i] = p.fixed_temperature(i) ? 1 : 0;
  // degree count, then both directions of every conducting contact, and the walls' terms
  std::vector<std::uint32_t> degree(n, 0);
  struct Degrees : IgnoreHeatTerms {
    std::uint32_t* degree;
    void contact(std::uint32_t i, std::uint32_t j, double h) const {
      if (h <= 0.0) return;
      ++degree[i];
      ++degree[j];
    }
  };
  visit_heat_terms(Degrees{{}, degree.data()});
  g.offsets.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) g.offsets[i + 1] = g.offsets[i] + degree[i];
  g.neighbors.resize(g.offsets[n]);
  g.conductance.resize(g.offsets[n]);
  std::vector<std::uint32_t> fill(g.offsets.begin(), g.offsets.end() - 1);
  struct Fill {
    ConductanceGraph* g;
    std::uint32_t* fill;
    void contact(std::uint32_t i, std::uint32_t j, double h) const {
      if (h <= 0.0) return;
      g->neighbors[fill[i]] = j;
      g->conductance[fill[i]++] = h;
      g->neighbors[fill[j]] = i;
      g->conductance[fill[j]++] = h;
    }
    void reservoir(std::uint32_t i, std::size_t, double h, double t_wall) const {
      g->boundary_conductance[i] += h;
      g->boundary_heat[i] += h * t_wall;
    }
    void source(std::uint32_t i, std::size_t, double q) const { g->source[i] += q; }
  };
  visit_heat_terms(Fill{&g, fill.data()});
  return g;
}

template Simulation<2>::SlotConductance Simulation<2>::slot_conductance() const;
template Simulation<3>::SlotConductance Simulation<3>::slot_conductance() const;
template double Simulation<2>::thermal_step_limit() const;
template double Simulation<3>::thermal_step_limit() const;
template void Simulation<2>::exchange_wall_heat(double);
template void Simulation<3>::exchange_wall_heat(double);
template void Simulation<2>::conduction_rates_from_graph();
template void Simulation<3>::conduction_rates_from_graph();
template ConductanceGraph Simulation<2>::conductance_graph() const;
template ConductanceGraph Simulation<3>::conductance_graph() const;

}  // namespace tdem
