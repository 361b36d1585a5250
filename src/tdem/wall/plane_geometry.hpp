#pragma once
// The plane wall (a line in 2D): the half-space on the side its unit normal points to holds
// the particles. Its contact with a particle is that of a flat surface, R* = R_i.
#include <algorithm>
#include <array>
#include <limits>
#include <string_view>
#include <utility>

#include "tdem/wall/wall_surface.hpp"

namespace tdem {

struct PlaneGeometry {
  static constexpr std::string_view kName = "plane";
  /// where the particles must be, for messages
  static constexpr std::string_view kParticleSide = "the side its normal points to";

  /// Overlap delta [m] of a sphere (centre c, radius r) with the wall and the unit normal n
  /// from the particle towards the wall; false when they do not touch.
  template <class W, int D>
  static bool touch(const W& w, const Vec<D>& c, double r, double& delta, Vec<D>& n) {
    delta = r - dot(c - w.point, w.normal);
    n = -w.normal;
    return delta > 0.0;
  }

  /// Signed distance of a point from the surface, positive on the particles' side [m].
  template <class W, int D>
  static double clearance(const W& w, const Vec<D>& c) {
    return dot(c - w.point, w.normal);
  }

  /// R* of the contact with a particle of radius r [m]: a flat surface, R* = r.
  static double effective_radius(double r) { return r; }

  /// Grows the box [lo, hi] to hold what the wall adds to the domain (its point).
  template <class W, int D>
  static void bounds(const W& w, Vec<D>& lo, Vec<D>& hi) {
    for (int d = 0; d < D; ++d) {
      lo[d] = std::min(lo[d], w.point[d]);
      hi[d] = std::max(hi[d], w.point[d]);
    }
  }

  /// The wall's surface inside the box [lo, hi]: the polygon (2D: the segment) where it
  /// cuts the box.
  template <class W, int D>
  static WallSurface surface(const W& w, const Vec<D>& lo, const Vec<D>& hi) {
    const Vec<D> centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    const Vec<D> n = unit_or_zero(w.normal);
    const Vec<D> c = centre - dot(centre - w.point, n) * n;  // the box centre on the plane
    WallSurface s;
    WallSurface::Cell cell;
    if constexpr (D == 2) {
      cell.kind = WallSurface::CellKind::line;
      for (const Vec2& p : line_cut(c, n, half))
        cell.nodes.push_back(s.add_point({{p[0], p[1], 0}}));
    } else {
      cell.kind = WallSurface::CellKind::polygon;
      for (const Vec3& p : plane_cut(c, n, half)) cell.nodes.push_back(s.add_point(p));
    }
    s.cells.push_back(std::move(cell));
    return s;
  }

  /// The polygon where the plane (point c, unit normal n) cuts the box c +- h, in order: a
  /// large square in the plane clipped against the six faces (Sutherland-Hodgman).
  static std::vector<Vec3> plane_cut(const Vec3& c, const Vec3& n, const Vec3& h) {
    Vec3 u, v;
    perpendicular_basis(n, u, v);
    const double big = 4.0 * norm(h);
    std::vector<Vec3> poly = {c + big * (u + v), c + big * (v - u), c - big * (u + v),
                              c + big * (u - v)};
    for (int d = 0; d < 3; ++d)
      for (double side : {-1.0, 1.0}) {
        // keep side * (x_d - c_d) <= h_d
        auto inside = [&](const Vec3& p) { return side * (p[d] - c[d]) - h[d]; };
        std::vector<Vec3> out;
        for (std::size_t k = 0; k < poly.size(); ++k) {
          const Vec3& a = poly[k];
          const Vec3& b = poly[(k + 1) % poly.size()];
          const double fa = inside(a), fb = inside(b);
          if (fa <= 0.0) out.push_back(a);
          if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0))
            out.push_back(a + (fa / (fa - fb)) * (b - a));
        }
        poly = std::move(out);
      }
    return poly;
  }

  /// The segment where the line (point c, unit normal n) crosses the rectangle c +- h.
  static std::array<Vec2, 2> line_cut(const Vec2& c, const Vec2& n, const Vec2& h) {
    const Vec2 t{{-n[1], n[0]}};
    double s = std::numeric_limits<double>::infinity();
    for (int d = 0; d < 2; ++d)
      if (std::abs(t[d]) > 1e-12) s = std::min(s, h[d] / std::abs(t[d]));
    return {c - s * t, c + s * t};
  }
};

}  // namespace tdem
