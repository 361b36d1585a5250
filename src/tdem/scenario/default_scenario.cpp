#include "tdem/scenario/default_scenario.hpp"

namespace tdem::scenario {

namespace {

// About 500 iron-like spheres (E softened to 5 MPa for speed, the contact radius corrected
// back to E = 200 GPa for conduction) fall into a 20 mm square box and settle. The floor is
// held at 350 K, so heat flows in from below while friction heats the bed where it slips.
constexpr std::string_view kSettlingBox =
    R"toml(# tdem default scenario: spheres settling in a heated box
[simulation]
dimension = 3
duration = 0.15          # [s]
impact_speed = 1.0       # [m/s], resolved with >= 50 steps per Hertz collision
seed = 42

[thermal]
initial_temperature = 300.0        # [K]
interval = 10                      # thermal update every 10 steps
contact_radius_correction = 2.0e11 # E_real [Pa]

[[material]]
name = "iron"
density = 7800.0          # [kg/m^3]
youngs_modulus = 5.0e6    # [Pa], softened
poisson_ratio = 0.29
restitution = 0.5
friction = 0.4
conductivity = 80.0       # [W/(m K)]
specific_heat = 450.0     # [J/(kg K)]

[[wall]]
name = "floor"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
material = "iron"
thermal = "fixed_temperature"
temperature = 350.0       # [K]

[[wall]]
name = "left"
point = [0.0, 0.0, 0.0]
normal = [1.0, 0.0, 0.0]
material = "iron"

[[wall]]
name = "right"
point = [0.02, 0.0, 0.0]
normal = [-1.0, 0.0, 0.0]
material = "iron"

[[wall]]
name = "front"
point = [0.0, 0.0, 0.0]
normal = [0.0, 1.0, 0.0]
material = "iron"

[[wall]]
name = "back"
point = [0.0, 0.02, 0.0]
normal = [0.0, -1.0, 0.0]
material = "iron"

[[particles]]
source = "random"
material = "iron"
box_min = [0.0, 0.0, 0.0]     # [m]
box_max = [0.02, 0.02, 0.04]  # [m]
count = 500
radius_min = 0.0009           # [m]
radius_max = 0.0011           # [m]

[output]
snapshot_interval = 0.05   # [s]
energy_interval = 0.001    # [s]
progress_interval = 1.0    # [s wall clock]
)toml";

}  // namespace

std::string_view default_scenario_toml() {
  return kSettlingBox;
}

}  // namespace tdem::scenario
