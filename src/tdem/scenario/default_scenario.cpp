#include "tdem/scenario/default_scenario.hpp"

namespace tdem::scenario {

namespace {

// A small high-velocity-compaction case in 2D: 300 iron-like disks are poured into a die
// (two side lines and a floor), a punch strikes the settled bed at 10 m/s, is caught on its
// rebound and rests on the compact, and the heat that the blow generated spreads through
// the frozen contact network while three probes at different heights record it.
//
// Modelling choices (MODEL.md §4–5):
// - E is softened 200x (1 GPa instead of 200 GPa) so that the Hertz-limited step stays near
//   0.26 us; contact_radius_correction = 2e11 gives conduction the real contact radius.
// - restitution 0.1 stands in for the plastic dissipation of iron powder struck at 10 m/s
//   (the contact law is elastic).
// - The striker is light (1 g, 50 mJ), scaled with the soft E so that overlaps stay below
//   ~20% of a radius during the blow. An elastic bed gives part of the blow back: a free
//   punch would rebound and launch the bed off the floor. So the blow lasts 1 ms (the
//   contact takes ~0.5 ms), then a second impact stage puts the punch, now as the
//   machine's 50 g ram at rest, back onto the compact, where it stays until all is quiet.
// Runs in about 15 s.
constexpr std::string_view kDieImpact2D =
    R"toml(# tdem default scenario: fill -> blow -> rest -> relax in a 2D die
[simulation]
dimension = 2
impact_speed = 10.0      # [m/s] the punch speed: the step resolves collisions at it
seed = 42

[thermal]
initial_temperature = 300.0        # [K]
interval = 10                      # thermal update every 10 mechanical steps
contact_radius_correction = 2.0e11 # E_real of iron [Pa]

[[material]]
name = "iron"
density = 7800.0          # [kg/m^3]
youngs_modulus = 1.0e9    # [Pa], softened 200x (see contact_radius_correction)
poisson_ratio = 0.29
restitution = 0.1         # stands in for plastic dissipation at 10 m/s
friction = 0.5
conductivity = 80.0       # [W/(m K)]
specific_heat = 450.0     # [J/(kg K)]

[[wall]]
name = "floor"
point = [0.0, 0.0]
normal = [0.0, 1.0]
material = "iron"

[[wall]]
name = "left"
point = [0.0, 0.0]
normal = [1.0, 0.0]
material = "iron"

[[wall]]
name = "right"
point = [0.02, 0.0]       # the die is 20 mm wide
normal = [-1.0, 0.0]
material = "iron"

[[wall]]
name = "punch"            # held above the powder until the blow
point = [0.0, 0.027]
normal = [0.0, -1.0]
material = "iron"

[[particles]]
source = "random"
material = "iron"
box_min = [0.0, 0.0]      # [m]
box_max = [0.02, 0.026]   # [m], about 45% filled: the bed settles to ~15 mm
count = 300
radius_min = 0.0004       # [m]
radius_max = 0.0006       # [m]

[[stage]]
type = "fill"             # settle under gravity until quiet
quiet_speed = 0.02        # [m/s]
check_interval = 0.001    # [s]
duration = 0.3            # [s] cap
measure_box = [0.0015, 0.001, 0.0185, 0.011]  # solid fraction inside the bed [m]

[[stage]]
type = "impact"
name = "blow"             # the punch strikes at 10 m/s; 1 ms covers contact and rebound
hammer = "punch"
hammer_mass = 0.001       # [kg]
hammer_speed = 10.0       # [m/s]
hammer_gap = 0.0001       # [m] above the highest particle
duration = 0.001          # [s]

[[stage]]
type = "impact"
name = "rest"             # the ram is caught and rests on the compact until quiet
hammer = "punch"
hammer_mass = 0.05        # [kg], 0.49 N on the compact
hammer_speed = 0.0
quiet_speed = 0.05        # [m/s]
duration = 0.1            # [s] cap

[[stage]]
type = "relax"            # frozen contact network, heat only (implicit)
duration = 600.0          # [s]: heat has crossed the compact after ~300 s
samples_per_decade = 10

[[probe]]
name = "bottom"
box_min = [0.006, 0.0015]
box_max = [0.014, 0.0045]

[[probe]]
name = "middle"
box_min = [0.006, 0.006]
box_max = [0.014, 0.009]

[[probe]]
name = "top"
box_min = [0.006, 0.0105]
box_max = [0.014, 0.0135]

[output]
snapshot_interval = 0.02  # [s] of coupled simulation, plus one at each stage end
progress_interval = 1.0   # [s wall clock]
fit_window = [1.0, 100.0] # [s] since the relax stage began: the rising part
)toml";

}  // namespace

std::string_view default_scenario_toml() {
  return kDieImpact2D;
}

}  // namespace tdem::scenario
