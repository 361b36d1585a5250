#include "tdem/io/vtk_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <system_error>
#include <type_traits>
#include <variant>

#include "tdem/io/run_directory.hpp"
#include "tdem/io/vtk_grid.hpp"

namespace tdem::io {

using namespace vtk;

namespace {

// ---------------------------------------------------------------------------------------
// Geometry helpers for the walls.

template <int D>
std::array<double, 3> to3(const Vec<D>& v) {
  if constexpr (D == 2)
    return {v[0], v[1], 0.0};
  else
    return {v[0], v[1], v[2]};
}

/// The particles' bounding box (centre +- radius), grown by 5 % of its largest side; a box
/// of side 2 mm around `fallback` when there are no particles.
template <int D>
void bounding_box(const ParticleStore<D>& p, const Vec<D>& fallback, Vec<D>& lo, Vec<D>& hi) {
  if (p.size() == 0) {
    for (int d = 0; d < D; ++d) lo[d] = fallback[d] - 1e-3, hi[d] = fallback[d] + 1e-3;
    return;
  }
  for (int d = 0; d < D; ++d) {
    lo[d] = std::numeric_limits<double>::infinity();
    hi[d] = -lo[d];
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < D; ++d) {
      if (!std::isfinite(p.x[i][d]) || !std::isfinite(p.radius[i])) continue;
      lo[d] = std::min(lo[d], p.x[i][d] - p.radius[i]);
      hi[d] = std::max(hi[d], p.x[i][d] + p.radius[i]);
    }
  double side = 0.0;
  for (int d = 0; d < D; ++d) {
    if (lo[d] > hi[d]) lo[d] = fallback[d], hi[d] = fallback[d];  // no finite particle
    side = std::max(side, hi[d] - lo[d]);
  }
  const double grow = side > 0.0 ? 0.05 * side : 1e-3;
  for (int d = 0; d < D; ++d) lo[d] -= grow, hi[d] += grow;
}

template <int D>
void add_wall_geometry(Grid& g, const Wall<D>& w, const Vec<D>& lo, const Vec<D>& hi) {
  // the wall's own surface inside the box (wall/*_geometry.hpp), as VTK cells
  const WallSurface surface =
      with_geometry(w.kind, [&]<class G>() { return G::surface(w, lo, hi); });
  std::vector<std::int64_t> index;
  for (const Vec3& p : surface.points) index.push_back(g.add_point(p[0], p[1], p[2]));
  for (const WallSurface::Cell& cell : surface.cells) {
    std::vector<std::int64_t> nodes;
    for (std::int64_t k : cell.nodes) nodes.push_back(index[k]);
    const auto type = cell.kind == WallSurface::CellKind::line        ? kVtkLine
                      : cell.kind == WallSurface::CellKind::poly_line ? kVtkPolyLine
                                                                      : kVtkPolygon;
    g.add_cell(type, nodes);
  }
}

}  // namespace

// -----------------------------------------------------------------------------------------

std::string pvd_collection(const std::vector<PvdEntry>& entries) {
  std::string out = "<?xml version=\"1.0\"?>\n";
  out += fmt::format("<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"{}\">\n",
                     byte_order());
  out += "<Collection>\n";
  for (const auto& e : entries)
    out += fmt::format("<DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time,
                       xml_attribute(e.file));
  out += "</Collection>\n</VTKFile>\n";
  return out;
}

namespace {

/// The particles' grid of particles_vtu.
template <int D>
Grid particle_grid(const ParticleStore<D>& p, double time,
                   const std::vector<std::string>& material_names) {
  const std::size_t n = p.size();
  Grid g;
  g.comments.push_back(fmt::format("thermodem particles, dimension {}, t = {} s", D, time));
  if (!material_names.empty()) {
    std::string s = "material ids:";
    for (std::size_t m = 0; m < material_names.size(); ++m)
      s +=
          fmt::format(" {} = {}{}", m, material_names[m], m + 1 < material_names.size() ? "," : "");
    g.comments.push_back(s);
  }
  add_time(g, time);
  // The store's arrays are borrowed, not copied (at 1e6 particles a copy is ~110 MB of
  // fresh pages); in 2D the points, velocities and spins get their zero z components here.
  auto doubles = [n](const auto& vectors) {  // (a Vec<3> is 3 packed doubles)
    static_assert(sizeof(vectors[0]) == 3 * sizeof(double));
    return View(std::span<const double>(reinterpret_cast<const double*>(vectors.data()), 3 * n));
  };
  auto borrow = [](const char* name, const auto& values) {
    return DataArray::borrow(name, 1, std::span(values.data(), values.size()));
  };
  std::vector<double> vel, spin;
  if constexpr (D == 3) {
    g.borrowed_points = std::get<std::span<const double>>(doubles(p.x));
  } else {
    g.points.reserve(3 * n);
    vel.reserve(3 * n);
    spin.reserve(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      g.points.insert(g.points.end(), {p.x[i][0], p.x[i][1], 0.0});
      vel.insert(vel.end(), {p.v[i][0], p.v[i][1], 0.0});
      spin.insert(spin.end(), {0.0, 0.0, p.w[i]});
    }
  }
  g.connectivity.resize(n);
  g.offsets.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    g.connectivity[i] = static_cast<std::int64_t>(i);
    g.offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  g.types.assign(n, static_cast<std::uint8_t>(kVtkVertex));
  static_assert(std::is_same_v<int, std::int32_t>, "material ids are written as Int32");
  g.scalars = "temperature";
  g.vectors = "velocity";
  g.point_data.push_back(borrow("radius", p.radius));
  if constexpr (D == 3) {
    g.point_data.push_back(DataArray::borrow("velocity", 3, doubles(p.v)));
    g.point_data.push_back(DataArray::borrow("angular_velocity", 3, doubles(p.w)));
  } else {
    g.point_data.push_back({"velocity", 3, std::move(vel)});
    g.point_data.push_back({"angular_velocity", 3, std::move(spin)});
  }
  g.point_data.push_back(borrow("temperature", p.temperature));
  g.point_data.push_back(borrow("heat_rate", p.heat_rate));
  g.point_data.push_back(borrow("material", p.material));
  g.point_data.push_back(borrow("id", p.id));
  g.point_data.push_back(borrow("flags", p.flags));
  return g;
}

}  // namespace

template <int D>
void write_particles_vtu(const ParticleStore<D>& p, double time, VtkEncoding encoding,
                         const std::vector<std::string>& material_names, int threads,
                         const TextSink& sink) {
  serialize(particle_grid(p, time, material_names), encoding, threads, sink);
}

template <int D>
std::string particles_vtu(const ParticleStore<D>& p, double time, VtkEncoding encoding,
                          const std::vector<std::string>& material_names) {
  return serialize(particle_grid(p, time, material_names), encoding);
}

template <int D>
std::string walls_vtu(const std::vector<Wall<D>>& walls, const ParticleStore<D>& p, double time,
                      VtkEncoding encoding) {
  Grid g;
  std::string names = fmt::format("thermodem walls, dimension {}, t = {} s; cells:", D, time);
  Vec<D> lo, hi;
  bounding_box(p, walls.empty() ? Vec<D>{} : walls.front().point, lo, hi);
  std::vector<std::int32_t> index, material, thermal, contacts;
  std::vector<double> temperature, heat, work, force, velocity;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const Wall<D>& w = walls[k];
    const std::size_t first = g.n_cells();
    add_wall_geometry(g, w, lo, hi);
    names += fmt::format(" {} = {} ({} cells){}", k, w.name, g.n_cells() - first,
                         k + 1 < walls.size() ? "," : "");
    for (std::size_t c = first; c < g.n_cells(); ++c) {
      index.push_back(static_cast<std::int32_t>(k));
      material.push_back(w.material);
      thermal.push_back(static_cast<std::int32_t>(w.thermal));
      contacts.push_back(w.contacts);
      temperature.push_back(w.temperature);
      heat.push_back(w.heat);
      work.push_back(w.work);
      const auto f = to3(w.force);
      const auto v = to3(w.velocity);
      force.insert(force.end(), f.begin(), f.end());
      velocity.insert(velocity.end(), v.begin(), v.end());
    }
  }
  g.comments.push_back(names);
  add_time(g, time);
  g.cell_data.push_back({"wall_index", 1, std::move(index)});
  g.cell_data.push_back({"material", 1, std::move(material)});
  g.cell_data.push_back({"thermal_condition", 1, std::move(thermal)});
  g.cell_data.push_back({"temperature", 1, std::move(temperature)});
  g.cell_data.push_back({"heat", 1, std::move(heat)});
  g.cell_data.push_back({"work", 1, std::move(work)});
  g.cell_data.push_back({"contacts", 1, std::move(contacts)});
  g.cell_data.push_back({"force", 3, std::move(force)});
  g.cell_data.push_back({"velocity", 3, std::move(velocity)});
  return serialize(g, encoding);
}

// -----------------------------------------------------------------------------------------

VtkSeriesWriter::VtkSeriesWriter(std::filesystem::path directory, VtkEncoding encoding)
    : m_directory(std::move(directory)), m_encoding(encoding) {
  std::error_code ec;
  std::filesystem::create_directories(m_directory, ec);
  if (!std::filesystem::is_directory(m_directory))
    throw std::runtime_error("cannot create the VTK output folder " + m_directory.string() +
                             (ec ? ": " + ec.message() : std::string()));
}

std::string VtkSeriesWriter::snapshot_file_name(std::size_t index) {
  return fmt::format("snapshot_{:06d}.vtu", index);
}

std::string VtkSeriesWriter::walls_file_name(std::size_t index) {
  return fmt::format("walls_{:06d}.vtu", index);
}

template <int D>
std::string VtkSeriesWriter::write(double time, const ParticleStore<D>& particles, int threads) {
  const std::string name = snapshot_file_name(count());
  AtomicFileWriter file(m_directory / name);
  write_particles_vtu(particles, time, m_encoding, m_material_names, threads,
                      [&](std::string_view piece) { file.write(piece); });
  file.commit();
  std::vector<PvdEntry> next = m_particles;
  next.push_back({time, name});
  write_file_atomically(m_directory / "particles.pvd", pvd_collection(next));
  m_particles = std::move(next);
  return name;
}

template <int D>
std::string VtkSeriesWriter::write(double time, const ParticleStore<D>& particles,
                                   const std::vector<Wall<D>>& walls, int threads) {
  const std::string name = write(time, particles, threads);
  const std::string walls_name = walls_file_name(count() - 1);
  write_file_atomically(m_directory / walls_name, walls_vtu(walls, particles, time, m_encoding));
  std::vector<PvdEntry> next = m_walls;
  next.push_back({time, walls_name});
  write_file_atomically(m_directory / "walls.pvd", pvd_collection(next));
  m_walls = std::move(next);
  return name;
}

template void write_particles_vtu<2>(const ParticleStore<2>&, double, VtkEncoding,
                                     const std::vector<std::string>&, int, const TextSink&);
template void write_particles_vtu<3>(const ParticleStore<3>&, double, VtkEncoding,
                                     const std::vector<std::string>&, int, const TextSink&);
template std::string particles_vtu<2>(const ParticleStore<2>&, double, VtkEncoding,
                                      const std::vector<std::string>&);
template std::string particles_vtu<3>(const ParticleStore<3>&, double, VtkEncoding,
                                      const std::vector<std::string>&);
template std::string walls_vtu<2>(const std::vector<Wall<2>>&, const ParticleStore<2>&, double,
                                  VtkEncoding);
template std::string walls_vtu<3>(const std::vector<Wall<3>>&, const ParticleStore<3>&, double,
                                  VtkEncoding);
template std::string VtkSeriesWriter::write<2>(double, const ParticleStore<2>&, int);
template std::string VtkSeriesWriter::write<3>(double, const ParticleStore<3>&, int);
template std::string VtkSeriesWriter::write<2>(double, const ParticleStore<2>&,
                                               const std::vector<Wall<2>>&, int);
template std::string VtkSeriesWriter::write<3>(double, const ParticleStore<3>&,
                                               const std::vector<Wall<3>>&, int);

}  // namespace tdem::io
