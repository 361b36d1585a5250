#pragma once
// The registry of wall geometries: one struct per file (plane_geometry.hpp,
// cylinder_geometry.hpp), each answering touch, clearance, effective radius, bounds and its
// drawable surface. WallKind names them; with_geometry(kind, f) calls
// f.template operator()<Geometry>() for a wall's kind, so that loops over a wall's candidates
// choose once per wall.
#include <optional>
#include <string>
#include <string_view>

#include "tdem/wall/cylinder_geometry.hpp"
#include "tdem/wall/plane_geometry.hpp"

namespace tdem {

/// A wall's geometry (the order of with_geometry's dispatch).
enum class WallKind { plane, cylinder };

template <class F>
decltype(auto) with_geometry(WallKind kind, F&& f) {
  if (kind == WallKind::cylinder) return f.template operator()<CylinderGeometry>();
  return f.template operator()<PlaneGeometry>();
}

inline std::string_view geometry_name(WallKind kind) {
  return with_geometry(kind, []<class G>() { return G::kName; });
}

/// The kind named `name` ("plane", "cylinder"), if any.
inline std::optional<WallKind> find_geometry(std::string_view name) {
  for (WallKind k : {WallKind::plane, WallKind::cylinder})
    if (geometry_name(k) == name) return k;
  return std::nullopt;
}

}  // namespace tdem
