#pragma once
// `tdem study`: runs every system of a study into STUDY_DIR/<name>/ (several at once, each
// on its own thread with its own Simulation, log and folder), makes each run's figures,
// then writes comparison.json, comparison.md, study.toml and study.log and the side-by-side
// figure (docs/INPUT.md "Studies", docs/HVC_STUDY.md).
#include <functional>
#include <string>

#include "tdem/study/study_config.hpp"

namespace tdem::study {

struct StudyOptions {
  std::string out;             ///< the study folder
  bool force = false;          ///< reuse a non-empty folder, replacing an earlier study's outputs
  bool plots = true;           ///< make the PNG figures (scripts/plot_run.py, plot_study.py)
  int jobs = 0;                ///< systems at once; 0 = the study's `parallel`, else automatic
  std::function<bool()> stop;  ///< polled by every run
  std::function<std::string()> stop_reason;  ///< "signal 2"
};

/// Runs the study; returns the exit code (kExitOk, or the worst of the systems': 3 for a
/// numerical error, 130 when interrupted). Throws InputError before anything runs when the
/// folder cannot be used or a system fails its pre-run check.
int run_study(const StudyConfig& study, const StudyOptions& opt);

/// True for the names of the files `tdem study` writes in the study folder itself.
bool is_study_output_name(const std::string& filename);

}  // namespace tdem::study
