#include "tdem/scenario/default_scenario.hpp"

namespace tdem::scenario {

namespace {

// System A of the HVC study (docs/HVC_STUDY.md documents every value and its source): 800
// iron disks, R = 0.4-0.6 mm, are poured into a 30 mm die and settle without friction into a
// dense random packing; a 2 g punch strikes the bed at 10 m/s and is held where it turns,
// so the compact stays compressed; then 2000 s of heat flow through the frozen contact
// network, recorded by four probes at fixed heights. About 15 s of wall clock.
//
// Modelling choices (docs/MODEL.md §2-5):
// - "dense disk elements" (the paper): mass_model_2d = "cylinder", thickness 1 mm, so a
//   disk's mass is pi R^2 t rho and equal solid area means equal mass;
// - E is softened 200x (1 GPa instead of 200 GPa) so that the Hertz-limited step stays near
//   0.33 us; contact_radius_correction = 2e11 gives conduction the real contact radius;
// - restitution 0.1 stands in for the plastic dissipation of iron powder at 10 m/s;
// - the fill runs frictionless (friction = 0.0 in the fill stage only): the standard DEM
//   device for a dense packing; the powder's own mu = 0.5 applies from the blow on;
// - the punch mass: the largest round value whose held compact keeps the mean contact
//   overlap below ~5% of a radius (2 g: 4.5%; 3 g: 6.2%).
constexpr std::string_view kDieImpact2D =
    R"toml(# tdem default scenario: system A of the HVC study (docs/HVC_STUDY.md)
# fill (dense, frictionless) -> blow (10 m/s, punch held where it turns) -> relax (2000 s)
[simulation]
dimension = 2
impact_speed = 10.0        # [m/s] the punch speed: the step resolves collisions at it
seed = 42
mass_model_2d = "cylinder" # the paper's "dense disk element": m = pi R^2 t rho
thickness = 0.001          # [m] disk thickness t

[thermal]
initial_temperature = 300.0        # [K]
interval = 10                      # thermal update every 10 mechanical steps
contact_radius_correction = 2.0e11 # E_real of iron [Pa]: conduction sees the real contact
thermal_expansion = false          # rises of ~10 mK would change radii by ~1e-7 R

[[material]]
name = "iron"
density = 7800.0          # [kg/m^3]
youngs_modulus = 1.0e9    # [Pa], softened 200x (see contact_radius_correction)
poisson_ratio = 0.29
restitution = 0.1         # stands in for plastic dissipation at 10 m/s
friction = 0.5
conductivity = 80.0       # [W/(m K)], iron-based powder (the paper)
specific_heat = 450.0     # [J/(kg K)]
expansion = 1.2e-5        # [1/K], iron (unused while thermal_expansion is off)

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
point = [0.03, 0.0]       # the die is 30 mm wide
normal = [-1.0, 0.0]
material = "iron"

[[wall]]
name = "punch"            # held above the powder until the blow
point = [0.0, 0.05]
normal = [0.0, -1.0]
material = "iron"

[[particles]]
source = "random"
material = "iron"
box_min = [0.0, 0.0]      # [m]
box_max = [0.03, 0.048]   # [m], 44% filled: the bed settles to ~25 mm
count = 800
radius_min = 0.0004       # [m]
radius_max = 0.0006       # [m]

[[stage]]
type = "fill"
name = "fill"             # settle under gravity until quiet
friction = 0.0            # frictionless while it settles: a dense packing
quiet_speed = 0.02        # [m/s]
check_interval = 0.001    # [s]
duration = 0.5            # [s] cap
measure_box = [0.0015, 0.0015, 0.0285, 0.02]  # solid fraction inside the bed [m]

[[stage]]
type = "impact"
name = "blow"             # the punch strikes at 10 m/s and is held where it turns
hammer = "punch"
hammer_mass = 0.002       # [kg]: 0.1 J
hammer_speed = 10.0       # [m/s]
hammer_gap = 0.0001       # [m] above the highest particle
hold_hammer = true
quiet_speed = 0.02        # [m/s]
check_interval = 0.0005   # [s]
duration = 0.05           # [s] cap

[[stage]]
type = "relax"            # frozen contact network, heat only (implicit)
name = "relax"
duration = 2000.0         # [s]: the compact is isothermal after ~500 s
samples_per_decade = 10

[[probe]]
name = "y03mm"            # four probes at fixed heights above the floor
box_min = [0.005, 0.0015]
box_max = [0.025, 0.0045]

[[probe]]
name = "y08mm"
box_min = [0.005, 0.0065]
box_max = [0.025, 0.0095]

[[probe]]
name = "y13mm"
box_min = [0.005, 0.0115]
box_max = [0.025, 0.0145]

[[probe]]
name = "y18mm"
box_min = [0.005, 0.0165]
box_max = [0.025, 0.0195]

[output]
snapshot_interval = 0.02  # [s] of coupled simulation, plus one at each stage end
relax_snapshots_per_decade = 1
progress_interval = 5.0   # [s wall clock]
fit_window = "rise"       # each probe's rise, 10% to 90% of its final change
)toml";

}  // namespace

std::string_view default_scenario_toml() {
  return kDieImpact2D;
}

}  // namespace tdem::scenario
