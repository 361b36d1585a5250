#pragma once
// The pieces of the malformed-scenario tests (tests/unit/test_scenario_errors.cpp,
// test_scenario_limits.cpp): a case, the line its marker "# <-" sits on, and the sections
// of a valid 3D scenario (two spheres of R = 1 mm on a floor, E = 1e7 Pa: the stable step
// limit is t_c / 10 = 3.2e-5 s) to combine with one broken part per case.
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "tdem/core/error.hpp"
#include "tdem/scenario/scenario_loader.hpp"

namespace tdem::test::malformed {

struct BadCase {
  const char* name;
  std::string text;
  const char* key;        // expected key ("" = none)
  const char* substring;  // expected in the message
  int line = -1;          // -1: the line that carries the marker "# <-"
};

inline void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.name;
}

/// The line that carries the marker "# <-" (-1: none).
inline int marker_line(const std::string& text) {
  const auto pos = text.find("# <-");
  if (pos == std::string::npos) return -1;
  int line = 1;
  for (std::size_t k = 0; k < pos; ++k) line += text[k] == '\n';
  return line;
}

inline const std::string kSim = "[simulation]\ndimension = 3\nduration = 0.001\n";
inline const std::string kMat = "[[material]]\nname = \"iron\"\nyoungs_modulus = 1e7\n";
inline const std::string kFloor =
    "[[wall]]\nname = \"floor\"\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\nmaterial = \"iron\"\n";
inline const std::string kParticles =
    "[[particles]]\nmaterial = \"iron\"\nradius = 0.001\n"
    "positions = [[0, 0, 0.001], [0.003, 0, 0.001]]\n";

inline std::string with_sim(const std::string& sim) {
  return sim + kMat + kFloor + kParticles;
}
inline std::string with_mat(const std::string& mat) {
  return kSim + mat + kFloor + kParticles;
}
inline std::string with_wall(const std::string& wall) {
  return kSim + kMat + wall + kParticles;
}
inline std::string with_particles(const std::string& p) {
  return kSim + kMat + kFloor + p;
}

/// Loads c.text as "bad.toml" and asserts the InputError: its file, line and key, the
/// message's "bad.toml:LINE: 'KEY': " prefix, c.substring in it, and that it is one line.
inline void expect_refused(const BadCase& c, int line) {
  try {
    tdem::scenario::load_scenario_text(c.text, "bad.toml", ".");
    FAIL() << "accepted a malformed scenario";
  } catch (const tdem::InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.file(), "bad.toml");
    EXPECT_EQ(e.line(), line) << msg;
    EXPECT_EQ(e.key(), c.key) << msg;
    EXPECT_NE(msg.find("bad.toml:" + std::to_string(line) + ": "), std::string::npos) << msg;
    if (*c.key) {
      EXPECT_NE(msg.find(std::string("'") + c.key + "': "), std::string::npos) << msg;
    }
    EXPECT_NE(msg.find(c.substring), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "not one line: " << msg;
  }
}

}  // namespace tdem::test::malformed
