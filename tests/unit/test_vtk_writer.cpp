// VTK output (VTU snapshots, PVD collections, walls): the files are read back with small
// string parsers and the values compared exactly (ASCII doubles round-trip, binary is bitwise).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "tdem/io/vtk_writer.hpp"
#include "test_scenario_helpers.hpp"

namespace {

namespace fs = std::filesystem;
using tdem::ParticleStore;
using tdem::Vec2;
using tdem::Vec3;
using tdem::Wall;
using tdem::WallKind;
using tdem::io::VtkEncoding;
using tdem::io::VtkSeriesWriter;
using tdem::test::read_text;
using tdem::test::ScratchDir;

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t k = text.find(what); k != std::string::npos; k = text.find(what, k + 1)) ++n;
  return n;
}

/// The opening tag of the DataArray called `name` (empty when absent).
std::string array_tag(const std::string& xml, const std::string& name) {
  const std::size_t k = xml.find("Name=\"" + name + "\"");
  if (k == std::string::npos) return {};
  const std::size_t begin = xml.rfind('<', k);
  return xml.substr(begin, xml.find('>', k) - begin + 1);
}

std::string attribute(const std::string& tag, const std::string& key) {
  const std::size_t k = tag.find(" " + key + "=\"");
  if (k == std::string::npos) return {};
  const std::size_t begin = k + key.size() + 3;
  return tag.substr(begin, tag.find('"', begin) - begin);
}

/// The values of an ASCII DataArray, parsed with strtod.
std::vector<double> ascii_values(const std::string& xml, const std::string& name) {
  const std::size_t k = xml.find("Name=\"" + name + "\"");
  EXPECT_NE(k, std::string::npos) << name;
  if (k == std::string::npos) return {};
  const std::size_t begin = xml.find('>', k) + 1;
  const std::string body = xml.substr(begin, xml.find("</DataArray>", begin) - begin);
  std::vector<double> out;
  const char* p = body.c_str();
  for (char* end = nullptr;; p = end) {
    const double x = std::strtod(p, &end);
    if (end == p) break;
    out.push_back(x);
  }
  return out;
}

/// The values of an appended raw DataArray (header_type UInt64).
template <class T>
std::vector<T> binary_values(const std::string& xml, const std::string& name) {
  const std::string tag = array_tag(xml, name);
  EXPECT_EQ(attribute(tag, "format"), "appended") << name;
  const std::size_t base = xml.find("<AppendedData encoding=\"raw\">\n_");
  EXPECT_NE(base, std::string::npos);
  const std::size_t at = base + std::strlen("<AppendedData encoding=\"raw\">\n_") +
                         std::stoull(attribute(tag, "offset"));
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, xml.data() + at, sizeof bytes);
  EXPECT_EQ(bytes % sizeof(T), 0u);
  std::vector<T> out(bytes / sizeof(T));
  if (bytes) std::memcpy(out.data(), xml.data() + at + sizeof bytes, bytes);
  return out;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

ParticleStore<2> store_2d() {
  ParticleStore<2> p;
  p.add(Vec2{{0.1, 0.2}}, 1.0e-3 / 3.0, 0, 300.0 + 1.0 / 3.0);
  p.add(Vec2{{-0.001234567890123, 5e-7}}, 2.5e-4, 1, 1234.56789012345);
  p.add(Vec2{{1.0 / 7.0, -2.0 / 9.0}}, 7e-4, 0, 299.99999999999994);
  p.v[0] = Vec2{{1.0 / 3.0, -2.0}};
  p.w[0] = 12.345678901234567;
  p.w[2] = -1e-300;
  p.heat_rate[1] = -0.1;
  p.flags[2] = tdem::kFixedTemperature;
  p.id[1] = 42;
  return p;
}

ParticleStore<3> store_3d() {
  ParticleStore<3> p;
  p.add(Vec3{{0.0, 0.0, 1e-3}}, 1e-3, 0, 300.0);
  p.add(Vec3{{3e-3, 0.0, 1e-3}}, 1e-3, 2, 350.0 + std::sqrt(2.0));
  p.v[1] = Vec3{{0.1, 0.2, -0.3}};
  p.w[0] = Vec3{{1.0 / 3.0, 2.0 / 3.0, -1.0}};
  p.heat_rate[0] = 1.0 / 11.0;
  return p;
}

TEST(VtkWriter, Particles2DAsciiHoldEveryFieldAndRoundTrip) {
  const auto p = store_2d();
  const std::string xml = tdem::io::particles_vtu(p, 0.125);
  EXPECT_NE(xml.find("<VTKFile type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_NE(xml.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfPoints=\"3\" NumberOfCells=\"3\""), std::string::npos);
  EXPECT_EQ(xml.find("AppendedData"), std::string::npos);
  for (const char* name :
       {"radius", "velocity", "angular_velocity", "temperature", "heat_rate", "material", "id",
        "flags", "Points", "connectivity", "offsets", "types", "TimeValue"})
    EXPECT_EQ(attribute(array_tag(xml, name), "format"), "ascii") << name;
  EXPECT_EQ(attribute(array_tag(xml, "velocity"), "NumberOfComponents"), "3");
  EXPECT_EQ(attribute(array_tag(xml, "angular_velocity"), "NumberOfComponents"), "3");
  EXPECT_EQ(attribute(array_tag(xml, "Points"), "NumberOfComponents"), "3");
  EXPECT_EQ(attribute(array_tag(xml, "id"), "type"), "Int64");
  EXPECT_EQ(attribute(array_tag(xml, "material"), "type"), "Int32");
  EXPECT_EQ(ascii_values(xml, "TimeValue"), std::vector<double>{0.125});

  const auto pts = ascii_values(xml, "Points");
  const auto vel = ascii_values(xml, "velocity");
  const auto spin = ascii_values(xml, "angular_velocity");
  const auto temp = ascii_values(xml, "temperature");
  const auto rad = ascii_values(xml, "radius");
  const auto heat = ascii_values(xml, "heat_rate");
  ASSERT_EQ(pts.size(), 9u);
  ASSERT_EQ(spin.size(), 9u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(same_bits(pts[3 * i], p.x[i][0]) && same_bits(pts[3 * i + 1], p.x[i][1]));
    EXPECT_EQ(pts[3 * i + 2], 0.0);
    EXPECT_TRUE(same_bits(vel[3 * i], p.v[i][0]) && same_bits(vel[3 * i + 1], p.v[i][1]));
    EXPECT_EQ(vel[3 * i + 2], 0.0);
    EXPECT_EQ(spin[3 * i], 0.0);
    EXPECT_EQ(spin[3 * i + 1], 0.0);
    EXPECT_TRUE(same_bits(spin[3 * i + 2], p.w[i])) << spin[3 * i + 2];
    EXPECT_TRUE(same_bits(temp[i], p.temperature[i])) << temp[i];
    EXPECT_TRUE(same_bits(rad[i], p.radius[i]));
    EXPECT_TRUE(same_bits(heat[i], p.heat_rate[i]));
  }
  EXPECT_EQ(ascii_values(xml, "id"), (std::vector<double>{0, 42, 2}));
  EXPECT_EQ(ascii_values(xml, "material"), (std::vector<double>{0, 1, 0}));
  EXPECT_EQ(ascii_values(xml, "flags"), (std::vector<double>{0, 0, 2}));
  EXPECT_EQ(ascii_values(xml, "connectivity"), (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(ascii_values(xml, "offsets"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(ascii_values(xml, "types"), (std::vector<double>{1, 1, 1}));  // VTK_VERTEX
  EXPECT_EQ(count_of(xml, "<DataArray"), count_of(xml, "</DataArray>"));
}

TEST(VtkWriter, Particles3DAsciiRoundTripAndNameMaterials) {
  const auto p = store_3d();
  const std::string xml =
      tdem::io::particles_vtu(p, 2.0, VtkEncoding::ascii, {"iron", "glass", "x--y"});
  EXPECT_NE(xml.find("NumberOfPoints=\"2\" NumberOfCells=\"2\""), std::string::npos);
  EXPECT_NE(xml.find("0 = iron, 1 = glass, 2 = x- -y"), std::string::npos);  // comment-safe
  const auto pts = ascii_values(xml, "Points");
  const auto spin = ascii_values(xml, "angular_velocity");
  const auto vel = ascii_values(xml, "velocity");
  ASSERT_EQ(pts.size(), 6u);
  for (std::size_t i = 0; i < 2; ++i)
    for (int d = 0; d < 3; ++d) {
      EXPECT_TRUE(same_bits(pts[3 * i + d], p.x[i][d]));
      EXPECT_TRUE(same_bits(vel[3 * i + d], p.v[i][d]));
      EXPECT_TRUE(same_bits(spin[3 * i + d], p.w[i][d]));
    }
  EXPECT_TRUE(same_bits(ascii_values(xml, "temperature")[1], p.temperature[1]));
  EXPECT_TRUE(same_bits(ascii_values(xml, "heat_rate")[0], p.heat_rate[0]));
  EXPECT_EQ(ascii_values(xml, "material"), (std::vector<double>{0, 2}));
}

TEST(VtkWriter, RawBinaryIsBitExact) {
  auto p = store_3d();
  const std::string xml = tdem::io::particles_vtu(p, 0.5, VtkEncoding::raw_binary);
  EXPECT_NE(xml.find("<AppendedData encoding=\"raw\">"), std::string::npos);
  EXPECT_EQ(xml.find("format=\"ascii\""), std::string::npos);
  const auto pts = binary_values<double>(xml, "Points");
  const auto spin = binary_values<double>(xml, "angular_velocity");
  const auto temp = binary_values<double>(xml, "temperature");
  const auto id = binary_values<std::int64_t>(xml, "id");
  const auto mat = binary_values<std::int32_t>(xml, "material");
  const auto types = binary_values<std::uint8_t>(xml, "types");
  const auto offsets = binary_values<std::int64_t>(xml, "offsets");
  ASSERT_EQ(pts.size(), 6u);
  ASSERT_EQ(spin.size(), 6u);
  for (std::size_t i = 0; i < 2; ++i)
    for (int d = 0; d < 3; ++d) {
      EXPECT_TRUE(same_bits(pts[3 * i + d], p.x[i][d]));
      EXPECT_TRUE(same_bits(spin[3 * i + d], p.w[i][d]));
    }
  EXPECT_EQ(temp, p.temperature);
  EXPECT_EQ(id, p.id);
  EXPECT_EQ(mat, (std::vector<std::int32_t>{0, 2}));
  EXPECT_EQ(types, (std::vector<std::uint8_t>{1, 1}));
  EXPECT_EQ(offsets, (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(binary_values<double>(xml, "TimeValue"), std::vector<double>{0.5});
  // the XML after the data closes properly
  EXPECT_TRUE(xml.ends_with("\n</AppendedData>\n</VTKFile>\n"));
}

TEST(VtkWriter, NonFiniteValuesSwitchAsciiToBinary) {
  auto p = store_2d();
  p.temperature[1] = std::numeric_limits<double>::quiet_NaN();
  p.x[2][0] = std::numeric_limits<double>::infinity();
  const std::string xml = tdem::io::particles_vtu(p, 1.0, VtkEncoding::ascii);
  EXPECT_EQ(xml.find("format=\"ascii\""), std::string::npos);  // VTK cannot read "nan"
  const auto temp = binary_values<double>(xml, "temperature");
  ASSERT_EQ(temp.size(), 3u);
  EXPECT_TRUE(std::isnan(temp[1]));
  EXPECT_TRUE(same_bits(temp[0], p.temperature[0]));
  EXPECT_TRUE(std::isinf(binary_values<double>(xml, "Points")[6]));
}

TEST(VtkWriter, EmptyStoreGivesAnEmptyValidGrid) {
  for (auto enc : {VtkEncoding::ascii, VtkEncoding::raw_binary}) {
    const std::string xml = tdem::io::particles_vtu(ParticleStore<3>{}, 0.0, enc);
    EXPECT_NE(xml.find("NumberOfPoints=\"0\" NumberOfCells=\"0\""), std::string::npos);
    EXPECT_EQ(count_of(xml, "<DataArray"), 13);
  }
}

TEST(VtkWriter, SeriesWritesFilesAndAValidCollectionAfterEverySnapshot) {
  ScratchDir dir;
  const fs::path out = dir.path() / "vtk" / "nested";  // created by the writer
  VtkSeriesWriter writer(out);
  auto p = store_2d();
  const std::vector<double> times = {0.0, 1.0 / 3.0, 2.5e-7};
  for (std::size_t k = 0; k < times.size(); ++k) {
    p.temperature[0] += 1.0;
    EXPECT_EQ(writer.write(times[k], p), VtkSeriesWriter::snapshot_file_name(k));
    const std::string pvd = read_text((out / "particles.pvd").string());
    EXPECT_NE(pvd.find("<VTKFile type=\"Collection\""), std::string::npos);
    EXPECT_EQ(count_of(pvd, "<DataSet "), static_cast<int>(k + 1));  // valid after each one
    EXPECT_NE(pvd.find("</Collection>\n</VTKFile>"), std::string::npos);
  }
  EXPECT_EQ(writer.count(), 3u);
  EXPECT_EQ(VtkSeriesWriter::snapshot_file_name(2), "snapshot_000002.vtu");
  const std::string pvd = read_text((out / "particles.pvd").string());
  std::size_t at = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    at = pvd.find("<DataSet ", at + 1);
    ASSERT_NE(at, std::string::npos);
    const std::string tag = pvd.substr(at, pvd.find("/>", at) - at);
    EXPECT_TRUE(same_bits(std::strtod(attribute(tag, "timestep").c_str(), nullptr), times[k]))
        << tag;
    EXPECT_EQ(attribute(tag, "file"), VtkSeriesWriter::snapshot_file_name(k));
    const std::string vtu = read_text((out / attribute(tag, "file")).string());
    EXPECT_NEAR(ascii_values(vtu, "temperature")[0], p.temperature[0] - 2.0 + k, 1e-9);
    EXPECT_TRUE(same_bits(ascii_values(vtu, "TimeValue")[0], times[k]));
  }
  for (const auto& e : fs::directory_iterator(out))  // no leftovers of the atomic writes
    EXPECT_FALSE(e.path().filename().string().ends_with(".tmp")) << e.path();
}

TEST(VtkWriter, Walls3DPlaneCoversTheBedAndCylinderRingsLieOnTheRadius) {
  ParticleStore<3> p;
  p.add(Vec3{{-0.01, -0.02, 0.001}}, 0.001, 0);
  p.add(Vec3{{0.01, 0.02, 0.009}}, 0.001, 0);
  std::vector<Wall<3>> walls(2);
  walls[0].name = "floor";
  walls[0].point = Vec3{{0.0, 0.0, 0.0}};
  walls[0].normal = Vec3{{0.0, 0.0, 1.0}};
  walls[0].heat = 0.25;
  walls[1].name = "die";
  walls[1].kind = WallKind::cylinder;
  walls[1].point = Vec3{{0.0, 0.0, 0.0}};
  walls[1].normal = Vec3{{0.0, 0.0, 1.0}};
  walls[1].radius = 0.03;
  walls[1].thermal = tdem::WallThermal::fixed_temperature;

  ScratchDir dir;
  VtkSeriesWriter writer(dir.path());
  writer.write(0.5, p, walls);
  const std::string xml = read_text(dir.file("walls_000000.vtu"));
  EXPECT_NE(read_text(dir.file("walls.pvd")).find("file=\"walls_000000.vtu\""), std::string::npos);
  EXPECT_NE(xml.find("0 = floor (1 cells), 1 = die (13 cells)"), std::string::npos);
  const auto pts = ascii_values(xml, "Points");
  const auto types = ascii_values(xml, "types");
  const auto offsets = ascii_values(xml, "offsets");
  ASSERT_EQ(types.size(), 14u);  // 1 polygon + 5 rings + 8 axial lines
  EXPECT_EQ(types[0], 7.0);      // VTK_POLYGON
  EXPECT_EQ(types[1], 4.0);      // VTK_POLY_LINE
  EXPECT_EQ(types[13], 3.0);     // VTK_LINE
  ASSERT_EQ(offsets[0], 4.0);    // the floor: a rectangle
  // bounding box x [-0.011, 0.011], y [-0.021, 0.021], z [0, 0.01], grown by 5 % of 0.042
  const double grow = 0.05 * 0.042;
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(std::abs(pts[3 * k]), 0.011 + grow, 1e-12);
    EXPECT_NEAR(std::abs(pts[3 * k + 1]), 0.021 + grow, 1e-12);
    EXPECT_NEAR(pts[3 * k + 2], 0.0, 1e-15);
  }
  double zmin = 1.0, zmax = -1.0;
  for (std::size_t k = 4; k < pts.size() / 3; ++k) {
    EXPECT_NEAR(std::hypot(pts[3 * k], pts[3 * k + 1]), 0.03, 1e-12);
    zmin = std::min(zmin, pts[3 * k + 2]);
    zmax = std::max(zmax, pts[3 * k + 2]);
  }
  EXPECT_NEAR(zmin, -grow, 1e-12);
  EXPECT_NEAR(zmax, 0.01 + grow, 1e-12);
  const auto index = ascii_values(xml, "wall_index");
  EXPECT_EQ(index.front(), 0.0);
  EXPECT_EQ(index.back(), 1.0);
  EXPECT_EQ(ascii_values(xml, "heat")[0], 0.25);
  EXPECT_EQ(ascii_values(xml, "thermal_condition")[5], 1.0);
  EXPECT_EQ(attribute(array_tag(xml, "force"), "NumberOfComponents"), "3");
}

TEST(VtkWriter, TiltedPlaneCutIsAClosedPolygonOnThePlaneInsideTheBox) {
  ParticleStore<3> p;
  p.add(Vec3{{0.0, 0.0, 0.0}}, 0.5, 0);
  p.add(Vec3{{1.0, 2.0, 3.0}}, 0.5, 0);
  std::vector<Wall<3>> walls(1);
  walls[0].point = Vec3{{0.5, 1.0, 1.5}};
  const double s = 1.0 / std::sqrt(3.0);
  walls[0].normal = Vec3{{s, s, s}};
  const std::string xml = tdem::io::walls_vtu(walls, p, 0.0);
  const auto pts = ascii_values(xml, "Points");
  ASSERT_GE(pts.size(), 9u);   // at least a triangle
  EXPECT_LE(pts.size(), 18u);  // at most a hexagon
  const double grow = 0.05 * 4.0;
  for (std::size_t k = 0; k < pts.size() / 3; ++k) {
    const Vec3 q{{pts[3 * k], pts[3 * k + 1], pts[3 * k + 2]}};
    EXPECT_NEAR(tdem::dot(q - walls[0].point, walls[0].normal), 0.0, 1e-12);
    EXPECT_GE(q[0], -0.5 - grow - 1e-12);
    EXPECT_LE(q[0], 1.5 + grow + 1e-12);
    EXPECT_GE(q[2], -0.5 - grow - 1e-12);
    EXPECT_LE(q[2], 3.5 + grow + 1e-12);
  }
}

TEST(VtkWriter, Walls2DAreSegmentsAcrossTheBed) {
  ParticleStore<2> p;
  p.add(Vec2{{0.0, 0.001}}, 0.001, 0);
  p.add(Vec2{{0.01, 0.003}}, 0.001, 0);
  std::vector<Wall<2>> walls(2);
  walls[0].point = Vec2{{0.0, 0.0}};
  walls[0].normal = Vec2{{0.0, 1.0}};  // floor y = 0
  walls[1].point = Vec2{{-0.001, 0.0}};
  walls[1].normal = Vec2{{1.0, 0.0}};  // left wall x = -0.001
  const std::string xml = tdem::io::walls_vtu(walls, p, 0.0, VtkEncoding::raw_binary);
  const auto pts = binary_values<double>(xml, "Points");
  ASSERT_EQ(pts.size(), 12u);
  EXPECT_EQ(binary_values<std::uint8_t>(xml, "types"), (std::vector<std::uint8_t>{3, 3}));
  const double grow = 0.05 * 0.012;
  // floor from x = -0.001 - grow to 0.011 + grow at y = 0, z = 0
  EXPECT_NEAR(std::min(pts[0], pts[3]), -0.001 - grow, 1e-15);
  EXPECT_NEAR(std::max(pts[0], pts[3]), 0.011 + grow, 1e-15);
  EXPECT_EQ(pts[1], 0.0);
  EXPECT_EQ(pts[4], 0.0);
  EXPECT_EQ(pts[2], 0.0);
  // the left wall at x = -0.001 spans y over the bed
  EXPECT_NEAR(pts[6], -0.001, 1e-15);
  EXPECT_NEAR(std::min(pts[7], pts[10]), 0.0 - grow, 1e-15);
  EXPECT_NEAR(std::max(pts[7], pts[10]), 0.004 + grow, 1e-15);
}

}  // namespace
