#pragma once
// Small hand-built conductance graphs for the thermal unit tests.
#include <vector>

#include "tdem/thermal/conductance_graph.hpp"

namespace tdem::test {

/// A graph of n nodes with capacities c [J/K] and no bonds.
inline ConductanceGraph empty_graph(const std::vector<double>& c) {
  ConductanceGraph g;
  const std::size_t n = c.size();
  g.heat_capacity = c;
  g.boundary_conductance.assign(n, 0.0);
  g.boundary_heat.assign(n, 0.0);
  g.source.assign(n, 0.0);
  g.fixed.assign(n, 0);
  g.offsets.assign(n + 1, 0);
  return g;
}

/// Adds the symmetric bonds (i, j, H [W/K]) to a graph built by empty_graph.
struct Bond {
  std::uint32_t i, j;
  double h;
};
inline void set_bonds(ConductanceGraph& g, const std::vector<Bond>& bonds) {
  const std::size_t n = g.nodes();
  std::vector<std::uint32_t> degree(n, 0);
  for (const Bond& b : bonds) {
    ++degree[b.i];
    ++degree[b.j];
  }
  g.offsets.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) g.offsets[i + 1] = g.offsets[i] + degree[i];
  g.neighbors.resize(g.offsets[n]);
  g.conductance.resize(g.offsets[n]);
  std::vector<std::uint32_t> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (const Bond& b : bonds) {
    g.neighbors[fill[b.i]] = b.j;
    g.conductance[fill[b.i]++] = b.h;
    g.neighbors[fill[b.j]] = b.i;
    g.conductance[fill[b.j]++] = b.h;
  }
}

/// A chain 0 - 1 - ... - (n-1) with bond conductances h(k) between k and k+1.
template <class H>
ConductanceGraph chain(const std::vector<double>& c, H h) {
  ConductanceGraph g = empty_graph(c);
  std::vector<Bond> bonds;
  for (std::uint32_t k = 0; k + 1 < c.size(); ++k) bonds.push_back({k, k + 1, h(k)});
  set_bonds(g, bonds);
  return g;
}

}  // namespace tdem::test
