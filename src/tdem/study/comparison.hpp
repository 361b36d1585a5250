#pragma once
// The comparison of a study's systems (docs/HVC_STUDY.md): per system the numbers of
// docs/MODEL.md §6 taken from its run, the findings computed from them, and the two files that
// report them, comparison.json and comparison.md. Everything here is measured; nothing is
// assumed about which way the paper's claims come out.
#include <optional>
#include <string>
#include <vector>

#include "tdem/io/run_summary.hpp"
#include "tdem/study/study_config.hpp"

namespace tdem::study {

/// One system's run, as the study saw it.
struct SystemRun {
  const VariantConfig* variant = nullptr;
  std::string run_dir;  ///< relative to the study folder
  int exit_code = 0;
  io::RunSummary summary;
  double wall_clock = 0.0;  ///< [s]
};

struct ProbeMetrics {
  std::string name;
  std::vector<double> position;  ///< box centre or point [m]
  long members = 0;
  double A = 0.0, B = 0.0, R2 = 0.0;  ///< log fit dT = A ln t + B [K], R^2 [-]
  double fit_t0 = 0.0, fit_t1 = 0.0;  ///< its window [s since the relax stage began]
  double t_half = 0.0;                ///< time to half the final change [s]
  double final_rise = 0.0;            ///< change over the relax stage [K]
};

struct SystemMetrics {
  std::string name, label, role, run_dir, status;
  std::string mass_model;  ///< "cylinder" or "sphere" (2D disks), "3d"
  long particles = 0;
  double mass = 0.0;                 ///< [kg]
  double solid_fraction_fill = 0.0;  ///< at the end of the last stage before the first impact
  double coordination_fill = 0.0;
  double solid_fraction = 0.0;  ///< at the end of the run (the compact)
  double coordination = 0.0;
  double hammer_energy = 0.0;     ///< sum of 1/2 M v0^2 of the impact stages [J]
  double heat_generated = 0.0;    ///< friction + damping heat of the stages after the fill [J]
  double fill_heat = 0.0;         ///< heat generated while the bed was prepared [J]
  double damping_loss = 0.0;      ///< dissipated without becoming heat during the blow [J]
  double elastic_stored = 0.0;    ///< elastic energy held in the compact after the blow [J]
  double peak_temperature = 0.0;  ///< highest particle temperature sampled [K]
  double mean_rise = 0.0;         ///< rise of the mean temperature over the blow [K]
  double final_mean_temperature = 0.0;  ///< [K]
  double conductivity = 0.0;            ///< k_e (2D: W/K per unit depth), NaN when unmeasured
  double diffusivity = 0.0;             ///< D_e [m^2/s], NaN when unmeasured
  double t_half_geomean = 0.0;          ///< geometric mean of the probes' t_half [s]
  double wall_clock = 0.0;              ///< [s]
  std::vector<ProbeMetrics> probes;
};

/// Thresholds and definitions the findings use (docs/HVC_STUDY.md).
inline constexpr double kLogLawR2 = 0.95;  ///< the log law "holds" at a probe with R^2 >= this

struct Findings {
  // log law over every probe of every system
  double log_law_min_R2 = 0.0, log_law_median_R2 = 0.0;
  std::string log_law_min_at;  ///< "system/probe"
  long log_law_probes = 0, log_law_probes_holding = 0;
  std::optional<bool> log_law_holds;
  // A (dense) against B (loose)
  std::optional<bool> A_hotter_than_B;       ///< mean temperature rise over the blow
  std::optional<bool> A_peak_hotter_than_B;  ///< peak particle temperature
  // C (small uniform) against A
  std::optional<bool> C_faster_than_A;  ///< geometric mean of t_half(C)/t_half(A) < 1
  double t_half_ratio_C_A = 0.0;        ///< that geometric mean (NaN: no shared probe)
  long shared_probes = 0, probes_C_faster = 0;
  std::optional<bool> C_higher_diffusivity_than_A;  ///< D_e(C) > D_e(A)
};

struct Comparison {
  std::string study_name, description, study_file, base;
  int parallel = 1;
  double wall_clock = 0.0;  ///< the whole study [s]
  std::vector<SystemMetrics> systems;
  Findings findings;
};

/// The metrics of every system and the findings.
Comparison compare(const StudyConfig& study, const std::vector<SystemRun>& runs);

/// comparison.json (non-finite numbers as null).
std::string comparison_json(const Comparison& c);

/// comparison.md: the table of the systems, the probe fits and the findings in words.
std::string comparison_markdown(const Comparison& c);

}  // namespace tdem::study
