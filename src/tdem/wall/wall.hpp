#pragma once
// Walls: planes (lines in 2D) and, in 3D, a cylindrical die, each geometry in a file of its
// own (wall_geometries.hpp). A wall is rigid, has a material, may move with a prescribed
// velocity or as a free rigid body of mass M along its normal (the hammer), and has a
// thermal condition (docs/MODEL.md §3–4).
#include <cmath>
#include <string>

#include "tdem/core/vec.hpp"
#include "tdem/wall/wall_geometries.hpp"

namespace tdem {

enum class WallThermal { adiabatic, fixed_temperature, heat_flux };

template <int D>
struct alignas(64) Wall {
  std::string name;
  WallKind kind = WallKind::plane;
  Vec<D> point{};       ///< a point on the plane, or on the cylinder axis [m]
  Vec<D> normal{};      ///< plane: unit normal pointing to the particles' side; cylinder: unit axis
  double radius = 0.0;  ///< cylinder radius [m] (particles inside)
  int material = 0;
  Vec<D> velocity{};  ///< translation velocity [m/s]
  double mass = 0.0;  ///< > 0: a free rigid body moving along its normal (a hammer) [kg]
  bool held = false;  ///< a free wall caught and held in place (it no longer moves)
  WallThermal thermal = WallThermal::adiabatic;
  double temperature = 300.0;  ///< for fixed_temperature [K]
  double heat_flux = 0.0;      ///< for heat_flux: into the particles, per contact area [W/m^2]

  // accumulated during the run
  double heat = 0.0;  ///< heat taken up by the wall (friction share + conduction) [J]
  double work = 0.0;  ///< work done by the wall on the particles [J]
  Vec<D> force{};     ///< force the particles exert on the wall in the last step [N]
  int contacts = 0;   ///< particles touching in the last step

  /// Visits every field (checkpoints, src/tdem/io/checkpoint.*).
  template <class Archive>
  void persist(Archive& ar) {
    ar(name, kind, point, normal, radius, material, velocity, mass, held, thermal, temperature,
       heat_flux, heat, work, force, contacts);
  }

  /// Overlap [m] of a sphere (centre c, radius r) with the wall and the unit normal from the
  /// particle towards the wall. Returns false when they do not touch. (A loop over many
  /// particles takes the geometry once: with_geometry(kind, ...) and G::touch.)
  bool touch(const Vec<D>& c, double r, double& delta, Vec<D>& n) const {
    return with_geometry(kind, [&]<class G>() { return G::touch(*this, c, r, delta, n); });
  }

  /// Signed distance of a point from the wall surface, positive on the particles' side [m].
  double clearance(const Vec<D>& c) const {
    return with_geometry(kind, [&]<class G>() { return G::clearance(*this, c); });
  }
};

}  // namespace tdem
