#pragma once
// The drawable surface of a wall inside a box (for the walls' VTK files, io/vtk_writer.cpp):
// points and cells (segments, poly-lines, polygons), which each wall geometry builds for
// itself (plane_geometry.hpp, cylinder_geometry.hpp).
#include <cmath>
#include <cstdint>
#include <vector>

#include "tdem/core/vec.hpp"

namespace tdem {

struct WallSurface {
  enum class CellKind { line, poly_line, polygon };
  struct Cell {
    CellKind kind;
    std::vector<std::int64_t> nodes;  ///< indices into points
  };
  std::vector<Vec3> points;  ///< [m] (2D: z = 0)
  std::vector<Cell> cells;

  std::int64_t add_point(const Vec3& p) {
    points.push_back(p);
    return static_cast<std::int64_t>(points.size()) - 1;
  }
};

/// Two unit vectors perpendicular to the unit vector n and to each other.
inline void perpendicular_basis(const Vec3& n, Vec3& u, Vec3& v) {
  int k = 0;
  for (int d = 1; d < 3; ++d)
    if (std::abs(n[d]) < std::abs(n[k])) k = d;
  Vec3 e{};
  e[k] = 1.0;
  u = cross(n, e);
  u = u / norm(u);
  v = cross(n, u);
}

/// a / |a| (a unchanged when it is zero).
template <int D>
Vec<D> unit_or_zero(const Vec<D>& a) {
  const double l = norm(a);
  return l > 0.0 ? a / l : a;
}

}  // namespace tdem
