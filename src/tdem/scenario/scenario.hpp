#pragma once
// A scenario as plain data: what a scenario file says (ScenarioConfig, every default filled
// in) plus the particles its [[particles]] blocks produce. docs/INPUT.md documents each key.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tdem/core/radius_distribution.hpp"
#include "tdem/sim/health_limits.hpp"
#include "tdem/sim/sim_params.hpp"
#include "tdem/sim/stage_config.hpp"
#include "tdem/state/material.hpp"
#include "tdem/wall/wall.hpp"

namespace tdem::scenario {

/// A point or vector in scenario space; z (index 2) is 0 in 2D.
using Vec3d = std::array<double, 3>;

struct SimulationConfig {
  int dimension = 3;          ///< 2 or 3
  double duration = 0.0;      ///< simulated time [s], > 0; 0 when [[stage]] blocks are given
  std::optional<double> dt;   ///< explicit time step [s]; unset = automatic
  double dt_safety = 0.2;     ///< fraction of the Rayleigh time [-]
  double impact_speed = 1.0;  ///< speed the step must resolve a Hertz collision at [m/s]
  Vec3d gravity{};            ///< [m/s^2]; default -9.81 along y (2D) or z (3D)
  double skin = 0.0;          ///< neighbour skin [m]; 0 = automatic
  MassModel2D mass_model_2d = MassModel2D::sphere;
  double thickness = 0.0;  ///< disk thickness for the cylinder mass model [m]
  DampingModel damping_model = DampingModel::calibrated;
  bool rolling_resistance = false;
  std::uint64_t seed = 1;  ///< seeds random particle insertion
  int dt_line = 0;         ///< line of dt (for messages); 0 when not given
  int duration_line = 0;   ///< line of duration (for messages); 0 when not given
};

struct ThermalConfig {
  bool enabled = true;
  bool frictional_heat = true;
  bool damping_heat = false;
  bool thermal_expansion = false;
  double reference_temperature = 300.0;             ///< T_ref of the reference radii [K]
  int interval = 1;                                 ///< thermal update every N mechanical steps
  bool substep = false;                             ///< split unstable thermal steps into sub-steps
  double initial_temperature = 300.0;               ///< temperature of particles not given one [K]
  std::optional<double> contact_radius_correction;  ///< E_real [Pa]
  bool conduction = true;
  int contact_radius_correction_line = 0;  ///< where it is set (for messages)
  int interval_line = 0;                   ///< line of interval, else of [thermal]; 0 = absent
};

struct MaterialPairConfig {
  std::string a, b;  ///< material names
  std::optional<double> restitution, friction, rolling_friction;
  std::optional<int> contact_law;  ///< the law of the pair's contacts (contact_laws.hpp)
  /// values of that law's keys, in its kKeys order (NaN: from the materials)
  std::array<double, kLawKeys> law_values = Material::unset_law_values();
  int line = 0;
};

struct WallConfig {
  std::string name;
  WallKind kind = WallKind::plane;
  Vec3d point{};        ///< [m]
  Vec3d normal{};       ///< plane: unit normal to the particles' side; cylinder: unit axis
  double radius = 0.0;  ///< cylinder radius [m]
  std::string material;
  Vec3d velocity{};   ///< [m/s]
  double mass = 0.0;  ///< > 0: free rigid body along its normal [kg]
  WallThermal thermal = WallThermal::adiabatic;
  double temperature = 300.0;  ///< fixed_temperature [K]
  double heat_flux = 0.0;      ///< heat_flux into the particles [W/m^2]
  int line = 0;
};

enum class ParticleSource { list, csv, lammps_dump, lattice, random };

struct ParticleBlockConfig {
  ParticleSource source = ParticleSource::list;
  std::string material;               ///< default material (csv rows may name their own)
  std::optional<double> temperature;  ///< [K]; unset = thermal.initial_temperature
  Vec3d velocity{};                   ///< [m/s]
  bool fixed = false;                 ///< kFixedMotion
  bool fixed_temperature = false;     ///< kFixedTemperature
  double overlap_tolerance = 1e-3;    ///< accepted overlap / smaller radius [-]
  int line = 0;                       ///< line of the [[particles]] header
  int count_line = 0;  ///< line of what sets the count: positions, counts, count or file
  // list
  std::vector<Vec3d> positions;     ///< [m]
  std::vector<int> position_lines;  ///< scenario line of each position
  std::vector<double> radii;        ///< per particle [m] (or one radius for all)
  std::vector<Vec3d> velocities;    ///< optional per particle [m/s]
  // list, lattice, random
  std::optional<double> radius;  ///< one radius for all [m]
  // csv, lammps_dump
  std::string file;                ///< as written in the scenario
  std::string path;                ///< resolved against the scenario's folder
  int file_line = 0;               ///< scenario line of the file key
  std::vector<std::string> types;  ///< lammps_dump: material name of type 1, 2, ...
  // lattice
  double spacing = 0.0;                 ///< nearest-neighbour distance [m]
  std::array<long, 3> counts{1, 1, 1};  ///< particles per axis
  Vec3d origin{};                       ///< [m]
  // random
  Vec3d box_min{}, box_max{};  ///< [m]
  long count = 0;
  double radius_min = 0.0, radius_max = 0.0;  ///< radius range (truncation window) [m]
  /// random: radius distribution inside [radius_min, radius_max]
  RadiusDistributionKind distribution = RadiusDistributionKind::uniform;
  double radius_mean = 0.0;  ///< normal: mean radius; lognormal: median radius [m]
  double radius_sd = 0.0;    ///< normal: standard deviation [m]; lognormal: sd of ln R [-]
  long attempts = 1000;      ///< attempts per particle before giving up
};

struct RegionConfig {
  Vec3d min{}, max{};                 ///< box corners [m]
  std::optional<double> temperature;  ///< [K]
  std::optional<bool> fixed, fixed_temperature;
  int line = 0;
};

/// A [[probe]]: a point, or a box whose particle centres it averages (docs/MODEL.md §6).
struct ProbeConfig {
  std::string name;
  bool box = false;
  Vec3d point{};               ///< point probe [m]
  Vec3d box_min{}, box_max{};  ///< box probe [m]
  int line = 0;
  /// The point, or the box centre [m].
  Vec3d position() const {
    if (!box) return point;
    return {0.5 * (box_min[0] + box_max[0]), 0.5 * (box_min[1] + box_max[1]),
            0.5 * (box_min[2] + box_max[2])};
  }
};

struct OutputConfig {
  double snapshot_interval = 0.0;  ///< [s]; 0 = first, stage ends and last only
  bool vtk = true;                 ///< VTK snapshots (.vtu + .pvd) beside the CSV ones
  double energy_interval = 0.0;    ///< [s]; 0 = automatic per stage (docs/INPUT.md)
  double progress_interval = 2.0;  ///< wall-clock [s]; 0 = no progress lines
  double probe_interval = 0.0;     ///< coupled-stage probe sampling [s]; 0 = automatic
  /// checkpoints (docs/RELIABILITY.md): wall-clock interval [s] (0 = none), every N
  /// coupled steps and every N relax samples (0 = none); one is also written on a stop
  double checkpoint_interval = 600.0;
  long checkpoint_steps = 0;
  long checkpoint_samples = 0;
  /// relaxation-stage window of the log fit [s since the stage began]; unset = last two
  /// decades of the last relax stage
  std::optional<std::array<double, 2>> fit_window;
  /// fit_window = "rise": each probe's own window, from the last time its change is at
  /// most fit_rise_fractions[0] of its final change to the first time it reaches
  /// fit_rise_fractions[1] of it (the rising part of its curve)
  bool fit_rise = false;
  std::array<double, 2> fit_rise_fractions{0.1, 0.9};
  /// relax stages: snapshots on a logarithmic grid of stage time, this many per decade
  /// (0 = only at the stage end)
  double relax_snapshots_per_decade = 1.0;
};

/// Contact friction that applies during one fill stage only: a packing-preparation device
/// (a frictionless fill packs densely, a rough one loosely). Every particle material, every
/// material pair and every wall contact uses it while the stage runs; the materials' own
/// values return when it ends.
struct StageContactOverride {
  std::optional<double> friction;          ///< mu during the stage [-]
  std::optional<double> rolling_friction;  ///< mu_r during the stage [-]; > 0 switches
                                           ///< rolling resistance on for the stage
  bool any() const { return friction || rolling_friction; }
};

struct ScenarioConfig {
  std::string file;      ///< the scenario file as given (for messages)
  std::string base_dir;  ///< folder that relative paths are resolved against
  SimulationConfig simulation;
  ThermalConfig thermal;
  std::vector<Material> materials;
  std::vector<int> material_lines;
  std::vector<MaterialPairConfig> material_pairs;
  std::vector<WallConfig> walls;
  std::vector<ParticleBlockConfig> particle_blocks;
  std::vector<RegionConfig> regions;
  /// The stages to run, in order. Without [[stage]] blocks: one "run" stage of
  /// simulation.duration (stages_given = false).
  std::vector<StageConfig> stages;
  bool stages_given = false;
  /// Per stage (same length as stages): its contact override (fill stages only).
  std::vector<StageContactOverride> stage_contact;
  std::vector<ProbeConfig> probes;
  OutputConfig output;
  HealthLimits checks;  ///< [checks]: the run's health check (docs/RELIABILITY.md)

  int dimension() const { return simulation.dimension; }
  /// index of a material by name, -1 when undefined
  int material_index(const std::string& name) const;
};

/// One particle as the scenario defines it.
struct ParticleSpec {
  Vec3d x{};                 ///< centre [m]
  Vec3d v{};                 ///< velocity [m/s]
  double radius = 0.0;       ///< [m]
  double temperature = 0.0;  ///< [K]
  int material = 0;          ///< index into ScenarioConfig::materials
  std::uint8_t flags = 0;    ///< ParticleFlag bits
  int block = 0;             ///< index of its [[particles]] block
  long entry = 0;            ///< index inside its block
  int line = 0;              ///< line in its source (scenario or data file); 0 unknown
};

/// Bounds on what loading a scenario may take (src/tdem/scenario/scenario_limits.hpp has
/// the defaults and the checks). A scenario beyond one is refused with an InputError
/// before the memory or time is spent; the fuzz target lowers them.
struct LoadLimits {
  long max_particles = 100'000'000;  ///< in all [[particles]] blocks together
  /// refuse a scenario whose estimated memory exceeds the machine's physical memory
  bool check_memory = true;
  std::uint64_t max_data_file_bytes = 4ULL << 30;  ///< a CSV or LAMMPS dump file [bytes]
  /// random insertion: most trials of one block (besides its own attempts x count)
  long max_insertion_trials = 1'000'000'000'000L;
};

/// A loaded, validated scenario: ready to build a Simulation from.
struct Scenario {
  LoadLimits limits;  ///< the bounds it was loaded under
  ScenarioConfig config;
  std::vector<ParticleSpec> particles;
  std::vector<std::string> warnings;  ///< things worth telling the user, not errors
};

}  // namespace tdem::scenario
