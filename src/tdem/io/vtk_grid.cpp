#include "tdem/io/vtk_grid.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <iterator>
#include <type_traits>

namespace tdem::io::vtk {

namespace {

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

}  // namespace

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

}  // namespace tdem::io::vtk
