#pragma once
// The cylindrical die (3D only): particles inside a cylinder of radius `radius` about the
// axis through `point` along the unit vector `normal`. Its contact with a particle is taken
// as that of a flat surface, R* = R_i (the die's radius is many particle radii; the concave
// curvature would raise R* by a factor 1 / (1 - R_i / R_die) in one direction only).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>

#include "tdem/wall/wall_surface.hpp"

namespace tdem {

struct CylinderGeometry {
  static constexpr std::string_view kName = "cylinder";
  static constexpr std::string_view kParticleSide = "inside the cylinder";

  /// As PlaneGeometry::touch; the normal points from the axis out through the particle
  /// (also when apart: releasing a contact needs it). 2D: never touches.
  template <class W, int D>
  static bool touch(const W& w, const Vec<D>& c, double r, double& delta, Vec<D>& n) {
    if constexpr (D == 3) {
      Vec<D> rel = c - w.point;
      rel -= dot(rel, w.normal) * w.normal;
      const double rho = norm(rel);
      delta = r - (w.radius - rho);
      if (rho <= 0.0) return false;
      n = rel / rho;
      return delta > 0.0;
    }
    return false;
  }

  template <class W, int D>
  static double clearance(const W& w, const Vec<D>& c) {
    Vec<D> rel = c - w.point;
    rel -= dot(rel, w.normal) * w.normal;
    return w.radius - norm(rel);
  }

  static double effective_radius(double r) { return r; }

  /// Grows the box [lo, hi] by the cylinder's point +- radius.
  template <class W, int D>
  static void bounds(const W& w, Vec<D>& lo, Vec<D>& hi) {
    for (int d = 0; d < D; ++d) {
      lo[d] = std::min(lo[d], w.point[d] - w.radius);
      hi[d] = std::max(hi[d], w.point[d] + w.radius);
    }
  }

  /// Rings and axial lines of the cylinder over the box's axial extent (2D: none).
  template <class W, int D>
  static WallSurface surface(const W& w, const Vec<D>& lo, const Vec<D>& hi) {
    WallSurface g;
    if constexpr (D == 3) {
      const Vec3 n = unit_or_zero(w.normal);
      double s0 = std::numeric_limits<double>::infinity(), s1 = -s0;
      for (int corner = 0; corner < 8; ++corner) {
        Vec3 q;
        for (int d = 0; d < 3; ++d) q[d] = (corner >> d) & 1 ? hi[d] : lo[d];
        const double s = dot(q - w.point, n);
        s0 = std::min(s0, s);
        s1 = std::max(s1, s);
      }
      Vec3 u, v;
      perpendicular_basis(n, u, v);
      constexpr int kRings = 5, kSegments = 64, kAxial = 8;
      auto at = [&](double s, double phi) {
        return g.add_point(w.point + s * n + w.radius * (std::cos(phi) * u + std::sin(phi) * v));
      };
      for (int r = 0; r < kRings; ++r) {
        const double s = s0 + (s1 - s0) * r / (kRings - 1);
        WallSurface::Cell ring{WallSurface::CellKind::poly_line, {}};
        for (int k = 0; k < kSegments; ++k)
          ring.nodes.push_back(at(s, 2.0 * std::numbers::pi * k / kSegments));
        ring.nodes.push_back(ring.nodes.front());
        g.cells.push_back(std::move(ring));
      }
      for (int k = 0; k < kAxial; ++k) {
        const double phi = 2.0 * std::numbers::pi * k / kAxial;
        g.cells.push_back({WallSurface::CellKind::line, {at(s0, phi), at(s1, phi)}});
      }
    }
    return g;
  }
};

}  // namespace tdem
