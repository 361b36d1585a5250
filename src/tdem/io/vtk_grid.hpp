#pragma once
// The in-memory unstructured grid a .vtu file is made of, and its serialisation (ASCII, or
// appended raw binary) into a TextSink, piece by piece. vtk_writer.cpp builds the particles'
// and the walls' grids; the arrays of a grid are its own copies or views of the caller's.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "tdem/io/text_blocks.hpp"
#include "tdem/io/vtk_writer.hpp"

namespace tdem::io::vtk {

using Values = std::variant<std::vector<double>, std::vector<std::int64_t>,
                            std::vector<std::int32_t>, std::vector<std::uint8_t>>;
using View = std::variant<std::span<const double>, std::span<const std::int64_t>,
                          std::span<const std::int32_t>, std::span<const std::uint8_t>>;

/// One named array of point, cell or field data: `components` values per tuple.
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

/// VTK cell types.
constexpr int kVtkVertex = 1;
constexpr int kVtkLine = 3;
constexpr int kVtkPolyLine = 4;
constexpr int kVtkPolygon = 7;

/// An unstructured grid: points, cells (connectivity, the end of each cell in it, VTK cell
/// types) and the data on them.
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

/// "LittleEndian" or "BigEndian", this machine's byte order.
const char* byte_order();
/// s with XML's special characters escaped, for an attribute value.
std::string xml_attribute(const std::string& s);
/// The grid's field data "TimeValue" [s] (ParaView's time of the dataset).
void add_time(Grid& g, double time);
/// The .vtu text of g, to `sink` piece by piece, the ASCII arrays formatted on `threads`
/// threads. An ASCII grid holding a non-finite double is written as raw_binary (VtkEncoding).
void serialize(const Grid& g, VtkEncoding encoding, int threads, const TextSink& sink);
/// The same, whole, on one thread.
std::string serialize(const Grid& g, VtkEncoding encoding);

}  // namespace tdem::io::vtk
