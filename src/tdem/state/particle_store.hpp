#pragma once
// ParticleStore<D>: the particles as a structure of arrays (docs/MODEL.md §2).
#include <cstdint>
#include <vector>

#include "tdem/core/vec.hpp"

namespace tdem {

/// Per-particle flags.
enum ParticleFlag : std::uint8_t {
  kFixedMotion = 1,       ///< held in place: no motion, still in contact and conducting
  kFixedTemperature = 2,  ///< temperature held constant (a thermostat particle)
};

template <int D>
struct ParticleStore {
  std::vector<std::int64_t> id;       ///< user-visible id, stable for the whole run
  std::vector<Vec<D>> x;              ///< centre [m]
  std::vector<Vec<D>> v;              ///< velocity [m/s]
  std::vector<Spin<D>> w;             ///< angular velocity [rad/s]
  std::vector<Vec<D>> f;              ///< force accumulator [N]
  std::vector<Spin<D>> torque;        ///< torque accumulator [N m]
  std::vector<double> radius0;        ///< reference radius R0 at T_ref [m]
  std::vector<double> radius;         ///< current radius R [m]
  std::vector<double> mass;           ///< m [kg] (constant under thermal expansion)
  std::vector<double> inertia;        ///< moment of inertia I [kg m^2]
  std::vector<double> temperature;    ///< T [K]
  std::vector<double> heat_rate;      ///< net conductive heat inflow in the last step [W]
  std::vector<double> heat_pending;   ///< frictional/damping heat not yet deposited [J]
  std::vector<double> heat_capacity;  ///< m c [J/K]
  std::vector<int> material;          ///< material id
  std::vector<std::uint8_t> flags;    ///< ParticleFlag bits

  std::size_t size() const { return x.size(); }

  /// Visits every field (checkpoints, src/tdem/io/checkpoint.*): a field added to the
  /// store must be added here.
  template <class Archive>
  void persist(Archive& ar) {
    ar(id, x, v, w, f, torque, radius0, radius, mass, inertia, temperature, heat_rate, heat_pending,
       heat_capacity, material, flags);
  }
  /// Reorders every field: place k takes particle order[k] (a permutation of 0 .. size-1).
  /// Ids travel with their particles. The fields are persist()'s, so a field added there is
  /// reordered too.
  void permute(const std::vector<std::uint32_t>& order) {
    auto reorder = [&order](auto&... fields) {
      auto apply = [&order](auto& field) {
        const auto old = field;
        for (std::size_t k = 0; k < order.size(); ++k) field[k] = old[order[k]];
      };
      (apply(fields), ...);
    };
    persist(reorder);
  }

  bool fixed_motion(std::size_t i) const { return flags[i] & kFixedMotion; }
  bool fixed_temperature(std::size_t i) const { return flags[i] & kFixedTemperature; }

  /// Appends a particle with zero velocity and spin; mass and inertia are set later by the
  /// simulation from the material and the mass model. Returns its index.
  std::size_t add(const Vec<D>& pos, double r, int mat, double temp = 300.0) {
    id.push_back(static_cast<std::int64_t>(x.size()));
    x.push_back(pos);
    v.push_back(Vec<D>{});
    w.push_back(Spin<D>{});
    f.push_back(Vec<D>{});
    torque.push_back(Spin<D>{});
    radius0.push_back(r);
    radius.push_back(r);
    mass.push_back(0.0);
    inertia.push_back(0.0);
    temperature.push_back(temp);
    heat_rate.push_back(0.0);
    heat_pending.push_back(0.0);
    heat_capacity.push_back(0.0);
    material.push_back(mat);
    flags.push_back(0);
    return x.size() - 1;
  }
};

}  // namespace tdem
