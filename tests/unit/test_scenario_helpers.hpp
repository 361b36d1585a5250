#pragma once
// Helpers shared by the scenario, io and run tests: a scratch folder and file writing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace tdem::test {

/// A fresh folder under the system temp dir, removed with the object.
class ScratchDir {
 public:
  ScratchDir() {
    std::random_device rd;
    const auto tag = std::to_string(rd()) + "_" + std::to_string(rd());
    m_path = std::filesystem::temp_directory_path() / ("tdem_test_" + tag);
    std::filesystem::create_directories(m_path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(m_path, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return m_path; }
  std::string file(const std::string& name) const { return (m_path / name).string(); }
  /// Writes name with the given content and returns its path.
  std::string write(const std::string& name, const std::string& content) const {
    std::ofstream out(m_path / name, std::ios::binary);
    out << content;
    return file(name);
  }

 private:
  std::filesystem::path m_path;
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// A small valid 3D scenario: two spheres (R = 1 mm) resting side by side on a floor.
inline const char* kTinyScenario3D = R"(
[simulation]
dimension = 3
duration = 0.001

[[material]]
name = "iron"
youngs_modulus = 1e7

[[wall]]
name = "floor"
point = [0, 0, 0]
normal = [0, 0, 1]
material = "iron"

[[particles]]
material = "iron"
radius = 0.001
positions = [[0, 0, 0.001], [0.003, 0, 0.001]]
)";

}  // namespace tdem::test
