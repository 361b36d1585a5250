#include "tdem/io/vtk_writer.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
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
#include "tdem/io/text_blocks.hpp"

namespace tdem::io {

namespace {

// ---------------------------------------------------------------------------------------
// A small in-memory unstructured grid and its serialisation (ASCII or appended raw).

using Values = std::variant<std::vector<double>, std::vector<std::int64_t>,
                            std::vector<std::int32_t>, std::vector<std::uint8_t>>;
using View = std::variant<std::span<const double>, std::span<const std::int64_t>,
                          std::span<const std::int32_t>, std::span<const std::uint8_t>>;

struct DataArray {
  DataArray(std::string n, int c, Values v)
      : name(std::move(n)), components(c), values(std::move(v)) {}
  /// The caller's array, which must outlive the grid's writing.
  static DataArray borrow(std::string n, int c, View v) {
    DataArray a(std::move(n), c, Values{});
    a.borrowed = v;
    return a;
  }
  std::string name;
  int components = 1;
  Values values;                 // the grid's own copy, or
  std::optional<View> borrowed;  // the caller's array
  View data() const {
    if (borrowed) return *borrowed;
    return std::visit([](const auto& v) -> View { return std::span(v.data(), v.size()); }, values);
  }
};

constexpr int kVtkVertex = 1;
constexpr int kVtkLine = 3;
constexpr int kVtkPolyLine = 4;
constexpr int kVtkPolygon = 7;

struct Grid {
  std::vector<double> points;                              // x, y, z per point [m], or
  std::optional<std::span<const double>> borrowed_points;  // the caller's
  std::vector<std::int64_t> connectivity;
  std::vector<std::int64_t> offsets;  // end of each cell in connectivity
  std::vector<std::uint8_t> types;
  std::vector<DataArray> point_data, cell_data, field_data;
  std::string scalars, vectors;  // active point attributes
  std::vector<std::string> comments;

  std::span<const double> point_values() const {
    return borrowed_points ? *borrowed_points : std::span<const double>(points);
  }
  std::size_t n_points() const { return point_values().size() / 3; }
  std::size_t n_cells() const { return types.size(); }
  std::int64_t add_point(double x, double y, double z) {
    points.insert(points.end(), {x, y, z});
    return static_cast<std::int64_t>(n_points() - 1);
  }
  void add_cell(int type, const std::vector<std::int64_t>& nodes) {
    connectivity.insert(connectivity.end(), nodes.begin(), nodes.end());
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(static_cast<std::uint8_t>(type));
  }
};

template <class T>
constexpr const char* type_name() {
  if constexpr (std::is_same_v<T, double>)
    return "Float64";
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return "Int64";
  else if constexpr (std::is_same_v<T, std::int32_t>)
    return "Int32";
  else
    return "UInt8";
}

bool finite(std::span<const double> v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

bool all_finite(const Grid& g) {
  if (!finite(g.point_values())) return false;
  for (const auto* group : {&g.point_data, &g.cell_data, &g.field_data})
    for (const auto& a : *group) {
      const View v = a.data();
      if (const auto* d = std::get_if<std::span<const double>>(&v); d && !finite(*d)) return false;
    }
  return true;
}

/// Text safe inside an XML comment: no "--", no trailing '-'.
std::string comment_safe(std::string s) {
  for (std::size_t k; (k = s.find("--")) != std::string::npos;) s.replace(k, 2, "- -");
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

std::string xml_attribute(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

const char* byte_order() {
  return std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
}

/// Writes a grid as one .vtu file, piece by piece into a sink: the XML as it is built, each
/// ASCII array formatted in blocks of tuples (on `threads` threads), and with raw_binary
/// the appended data straight from the grid's arrays after the XML that gives their offsets.
class Serializer {
 public:
  Serializer(VtkEncoding e, int threads, const TextSink& sink)
      : m_binary(e == VtkEncoding::raw_binary), m_threads(threads), m_sink(sink) {}

  void run(const Grid& g) {
    auto it = std::back_inserter(m_xml);
    fmt::format_to(it, "<?xml version=\"1.0\"?>\n");
    fmt::format_to(it,
                   "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"{}\" "
                   "header_type=\"UInt64\">\n",
                   byte_order());
    for (const auto& c : g.comments) fmt::format_to(it, "<!-- {} -->\n", comment_safe(c));
    fmt::format_to(it, "<UnstructuredGrid>\n");
    if (!g.field_data.empty()) {
      m_xml += "<FieldData>\n";
      for (const auto& a : g.field_data) array(a, true);
      m_xml += "</FieldData>\n";
    }
    fmt::format_to(it, "<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", g.n_points(),
                   g.n_cells());
    m_xml += "<PointData";
    if (!g.scalars.empty()) fmt::format_to(it, " Scalars=\"{}\"", g.scalars);
    if (!g.vectors.empty()) fmt::format_to(it, " Vectors=\"{}\"", g.vectors);
    m_xml += ">\n";
    for (const auto& a : g.point_data) array(a, false);
    m_xml += "</PointData>\n<CellData>\n";
    for (const auto& a : g.cell_data) array(a, false);
    m_xml += "</CellData>\n<Points>\n";
    array("Points", 3, g.point_values(), false);
    m_xml += "</Points>\n<Cells>\n";
    array("connectivity", 1, std::span<const std::int64_t>(g.connectivity), false);
    array("offsets", 1, std::span<const std::int64_t>(g.offsets), false);
    array("types", 1, std::span<const std::uint8_t>(g.types), false);
    m_xml += "</Cells>\n</Piece>\n</UnstructuredGrid>\n";
    if (m_binary) {
      m_xml += "<AppendedData encoding=\"raw\">\n_";
      flush();
      for (const std::string_view block : m_appended) {
        const std::uint64_t bytes = block.size();
        char header[sizeof bytes];
        std::memcpy(header, &bytes, sizeof bytes);
        m_sink(std::string_view(header, sizeof bytes));
        if (bytes > 0) m_sink(block);
      }
      m_xml += "\n</AppendedData>\n";
    }
    m_xml += "</VTKFile>\n";
    flush();
  }

 private:
  void flush() {
    if (m_xml.empty()) return;
    m_sink(m_xml);
    m_xml.clear();
  }

  void array(const DataArray& a, bool field) {
    std::visit([&](const auto& v) { array(a.name, a.components, v, field); }, a.data());
  }

  template <class T>
  void array(const std::string& name, int components, std::span<const T> v, bool field) {
    auto it = std::back_inserter(m_xml);
    fmt::format_to(it, "<DataArray type=\"{}\" Name=\"{}\"", type_name<T>(), xml_attribute(name));
    if (components != 1) fmt::format_to(it, " NumberOfComponents=\"{}\"", components);
    if (field) fmt::format_to(it, " NumberOfTuples=\"{}\"", v.size() / components);
    if (m_binary) {  // (the data follows the XML, in the order of the arrays)
      fmt::format_to(it, " format=\"appended\" offset=\"{}\"/>\n", m_appended_bytes);
      m_appended.emplace_back(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
      m_appended_bytes += sizeof(std::uint64_t) + v.size() * sizeof(T);
      return;
    }
    m_xml += " format=\"ascii\">\n";
    flush();
    // a tuple per line; doubles with the shortest digits that round-trip
    const auto c = static_cast<std::size_t>(components);
    auto tuples = [&](std::size_t lo, std::size_t hi, fmt::memory_buffer& out) {
      auto o = std::back_inserter(out);
      for (std::size_t k = lo * c; k < hi * c; ++k) {
        if constexpr (std::is_same_v<T, std::uint8_t>)
          fmt::format_to(o, FMT_COMPILE("{}"), static_cast<unsigned>(v[k]));
        else
          fmt::format_to(o, FMT_COMPILE("{}"), v[k]);
        out.push_back((k + 1) % c == 0 ? '\n' : ' ');
      }
    };
    format_in_blocks(v.size() / c, m_threads, tuples, m_sink);
    m_xml += "</DataArray>\n";
  }

  bool m_binary;
  int m_threads;
  const TextSink& m_sink;
  std::string m_xml;                         // XML not yet handed to the sink
  std::vector<std::string_view> m_appended;  // raw_binary: the arrays' bytes, in order
  std::uint64_t m_appended_bytes = 0;        // their offsets: headers and data so far
};

void serialize(const Grid& g, VtkEncoding encoding, int threads, const TextSink& sink) {
  if (encoding == VtkEncoding::ascii && !all_finite(g)) encoding = VtkEncoding::raw_binary;
  Serializer(encoding, threads, sink).run(g);
}

std::string serialize(const Grid& g, VtkEncoding encoding) {
  std::string text;
  serialize(g, encoding, 1, [&](std::string_view piece) { text.append(piece); });
  return text;
}

void add_time(Grid& g, double time) {
  g.field_data.push_back({"TimeValue", 1, std::vector<double>{time}});
}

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

/// Two unit vectors perpendicular to the unit vector n and to each other.
void basis(const Vec3& n, Vec3& u, Vec3& v) {
  int k = 0;
  for (int d = 1; d < 3; ++d)
    if (std::abs(n[d]) < std::abs(n[k])) k = d;
  Vec3 e{};
  e[k] = 1.0;
  u = cross(n, e);
  u = u / norm(u);
  v = cross(n, u);
}

/// The polygon where the plane (point c, unit normal n) cuts the box c +- h, in order: a
/// large square in the plane clipped against the six faces (Sutherland-Hodgman).
std::vector<Vec3> plane_cut(const Vec3& c, const Vec3& n, const Vec3& h) {
  Vec3 u, v;
  basis(n, u, v);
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
std::array<Vec2, 2> line_cut(const Vec2& c, const Vec2& n, const Vec2& h) {
  const Vec2 t{{-n[1], n[0]}};
  double s = std::numeric_limits<double>::infinity();
  for (int d = 0; d < 2; ++d)
    if (std::abs(t[d]) > 1e-12) s = std::min(s, h[d] / std::abs(t[d]));
  return {c - s * t, c + s * t};
}

template <int D>
Vec<D> unit(const Vec<D>& a) {
  const double l = norm(a);
  return l > 0.0 ? a / l : a;
}

template <int D>
void add_wall_geometry(Grid& g, const Wall<D>& w, const Vec<D>& lo, const Vec<D>& hi) {
  const Vec<D> centre = 0.5 * (lo + hi);
  const Vec<D> half = 0.5 * (hi - lo);
  const Vec<D> n = unit(w.normal);
  if (w.kind == WallKind::plane) {
    const Vec<D> c = centre - dot(centre - w.point, n) * n;  // the box centre on the plane
    if constexpr (D == 2) {
      const auto seg = line_cut(c, n, half);
      g.add_cell(kVtkLine,
                 {g.add_point(seg[0][0], seg[0][1], 0.0), g.add_point(seg[1][0], seg[1][1], 0.0)});
    } else {
      std::vector<std::int64_t> nodes;
      for (const Vec3& p : plane_cut(c, n, half)) nodes.push_back(g.add_point(p[0], p[1], p[2]));
      g.add_cell(kVtkPolygon, nodes);
    }
    return;
  }
  if constexpr (D == 3) {  // cylinder: rings and axial lines over the box's axial extent
    double s0 = std::numeric_limits<double>::infinity(), s1 = -s0;
    for (int corner = 0; corner < 8; ++corner) {
      Vec3 q;
      for (int d = 0; d < 3; ++d) q[d] = (corner >> d) & 1 ? hi[d] : lo[d];
      const double s = dot(q - w.point, n);
      s0 = std::min(s0, s);
      s1 = std::max(s1, s);
    }
    Vec3 u, v;
    basis(n, u, v);
    constexpr int kRings = 5, kSegments = 64, kAxial = 8;
    auto at = [&](double s, double phi) {
      const Vec3 p = w.point + s * n + w.radius * (std::cos(phi) * u + std::sin(phi) * v);
      return g.add_point(p[0], p[1], p[2]);
    };
    for (int r = 0; r < kRings; ++r) {
      const double s = s0 + (s1 - s0) * r / (kRings - 1);
      std::vector<std::int64_t> ring;
      for (int k = 0; k < kSegments; ++k)
        ring.push_back(at(s, 2.0 * std::numbers::pi * k / kSegments));
      ring.push_back(ring.front());
      g.add_cell(kVtkPolyLine, ring);
    }
    for (int k = 0; k < kAxial; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / kAxial;
      g.add_cell(kVtkLine, {at(s0, phi), at(s1, phi)});
    }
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
std::string VtkSeriesWriter::write(double time, const ParticleStore<D>& particles) {
  const std::string name = snapshot_file_name(count());
  AtomicFileWriter file(m_directory / name);
  write_particles_vtu(particles, time, m_encoding, m_material_names, m_threads,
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
                                   const std::vector<Wall<D>>& walls) {
  const std::string name = write(time, particles);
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
template std::string VtkSeriesWriter::write<2>(double, const ParticleStore<2>&);
template std::string VtkSeriesWriter::write<3>(double, const ParticleStore<3>&);
template std::string VtkSeriesWriter::write<2>(double, const ParticleStore<2>&,
                                               const std::vector<Wall<2>>&);
template std::string VtkSeriesWriter::write<3>(double, const ParticleStore<3>&,
                                               const std::vector<Wall<3>>&);

}  // namespace tdem::io
