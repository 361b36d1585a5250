#pragma once
// What the run's health check looks for (src/tdem/sim/health_check.hpp,
// docs/RELIABILITY.md), on its own so that the scenario can hold it.
#include <array>
#include <optional>

namespace tdem {

/// The time-step rule the likely-cause text compares with: the engine's defaults
/// (docs/INPUT.md "Time step": dt = min(dt_safety T_R, t_c / 50), dt_safety = 0.2).
inline constexpr double kHealthRayleighSafety = 0.2;      ///< dt_safety [-]
inline constexpr double kHealthStepsPerCollision = 50.0;  ///< steps per Hertz collision [-]

/// What the health check looks for, and how often. A limit of 0 switches its check off.
struct HealthLimits {
  /// Largest accepted overlap / smaller radius of a particle pair, or overlap / radius with
  /// a wall [-]. Not an accuracy limit but a sign of trouble: at half the radius the Hertz
  /// law means nothing and pairs start to pass through each other. Resolved blows of a
  /// free hammer on softened (E = 1 GPa) disks legitimately reach 0.06-0.19 at 10 m/s and
  /// 0.14-0.47 at 30 m/s (0.2-2 g hammer on a 0.65 g bed, tests/unit/test_health_check.cpp),
  /// so 0.1 would stop real HVC runs. 0 = off.
  double max_overlap_ratio = 0.5;
  /// Largest accepted growth of the ledger closure error since the stage started, as a
  /// fraction of the ledger scale: the largest of |initial total| and the largest |account|
  /// seen so far in the stage [-]. A resolved run closes to ~1e-4 or better. 0 = off.
  double energy_growth = 1e-2;
  /// The domain: `domain_box` (min x, y, (z), max x, y, (z)) [m] when set; otherwise the
  /// bounding box of the particles' surfaces and the wall points (cylinders: point ±
  /// radius) at the stage start, grown on every side by `domain_margin` times its largest
  /// extent (and by at least 10 largest radii). Walls' current points are always inside.
  std::optional<std::array<double, 6>> domain_box;
  double domain_margin = 1.0;  ///< [-] of the largest extent of the initial bounding box
  bool check_domain = true;    ///< false: particles may leave (an open outflow)
  /// Steps between two checks (every check is one pass over particles, listed pairs and
  /// walls; every 100 steps costs well below 1 % of the step). <= 0: only check().
  long interval = 100;
};

}  // namespace tdem
