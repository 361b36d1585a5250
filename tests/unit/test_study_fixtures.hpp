#pragma once
// A tiny base scenario and study for the study tests (tests/unit/test_scenario_study.cpp,
// tests/unit/test_io_study_command.cpp): a 6 mm 2D die, 30 disks, a fill, a held blow and a
// relaxation; the upper part starts at 400 K so that every probe sees heat move.
#include <sstream>
#include <string>

namespace tdem::test {

inline const char* kStudyBase2D = R"([simulation]
dimension = 2
impact_speed = 1.0
seed = 3
mass_model_2d = "cylinder"
thickness = 0.001

[thermal]
interval = 5

[[material]]
name = "iron"
youngs_modulus = 1e7
restitution = 0.3
friction = 0.5

[[wall]]
name = "floor"
point = [0, 0]
normal = [0, 1]
material = "iron"

[[wall]]
name = "left"
point = [0, 0]
normal = [1, 0]
material = "iron"

[[wall]]
name = "right"
point = [0.006, 0]
normal = [-1, 0]
material = "iron"

[[wall]]
name = "punch"
point = [0, 0.0125]
normal = [0, -1]
material = "iron"

[[particles]]
source = "random"
material = "iron"
box_min = [0, 0]
box_max = [0.006, 0.012]
count = 30
radius_min = 0.00035
radius_max = 0.00045

[[region]]
min = [0, 0.004]
max = [0.006, 0.012]
temperature = 400

[[stage]]
type = "fill"
name = "fill"
quiet_speed = 0.01
check_interval = 0.001
duration = 0.2

[[stage]]
type = "impact"
name = "blow"
hammer = "punch"
hammer_mass = 0.005
hammer_speed = 0.2
hold_hammer = true
quiet_speed = 0.01
duration = 0.05

[[stage]]
type = "relax"
duration = 100

[[probe]]
name = "low"
box_min = [0, 0]
box_max = [0.006, 0.002]

[[probe]]
name = "mid"
box_min = [0, 0.002]
box_max = [0.006, 0.004]

[output]
progress_interval = 0
fit_window = "rise"
)";

/// The base as inline tables of a study's [base] ("[x]" -> "[base.x]", "[[x]]" ->
/// "[[base.x]]").
inline std::string inline_base(const std::string& scenario) {
  std::istringstream in(scenario);
  std::string out = "[base]\n";
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("[["))
      line = "[[base." + line.substr(2);
    else if (line.starts_with("["))
      line = "[base." + line.substr(1);
    out += line + "\n";
  }
  return out;
}

/// Two systems: A is the base, B packs the same disks with a rough fill.
inline const char* kStudyVariants = R"(
[[variant]]
name = "A"
label = "as the base"

[[variant]]
name = "B"
label = "rough fill"
[[variant.stage]]
name = "fill"
friction = 1.0
rolling_friction = 0.2
)";

}  // namespace tdem::test
