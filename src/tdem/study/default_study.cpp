#include "tdem/study/study_config.hpp"

namespace tdem::study {

namespace {

// The paper's three systems with everything else equal (docs/HVC_STUDY.md). The base is the
// embedded default scenario, which is system A; B and C change one thing each.
constexpr std::string_view kThreeSystems =
    R"toml(# tdem default study: the paper's three particle systems (docs/HVC_STUDY.md)
[study]
name = "hvc_three_systems"
description = "dense polydisperse (A), the same powder packed loosely (B), smaller uniform particles of the same mass (C): same die, same punch, same blow"

[base]
default = true            # the embedded default scenario (tdem run without a file): system A

[[variant]]
name = "A"
label = "dense polydisperse"
# the base as it is: 800 disks, R = 0.4-0.6 mm, settled without friction (dense)

[[variant]]
name = "B"
label = "loose polydisperse"
# the same 800 disks (same seed: same radii, same mass), settled as a rough powder: with
# friction 1.0 and rolling friction 0.3 while they settle, a loose packing; from the blow
# on the powder is the same as in A (mu = 0.5, no rolling friction)
[[variant.stage]]
name = "fill"
friction = 1.0
rolling_friction = 0.3

[[variant]]
name = "C"
label = "small uniform"
# uniform R = 0.3 mm, as many as make the same mass (disks of equal thickness: the same
# solid area): sum R_A^2 / R_C^2 over A's 800 disks (seed 42) = 2274.3, so 2274 disks
# (mass within 0.02 % of A's); settled like A (frictionless)
[[variant.particles]]
unset = ["radius_min", "radius_max"]
radius = 0.0003
count = 2274
)toml";

}  // namespace

std::string_view default_study_toml() {
  return kThreeSystems;
}

}  // namespace tdem::study
