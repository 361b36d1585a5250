#pragma once
// A study (STUDY.toml, docs/INPUT.md "Studies"): a base scenario and named variants that
// override some of its keys; `tdem study` runs every variant and compares them
// (docs/HVC_STUDY.md). Loading validates the whole study, every variant as a complete
// scenario, before anything runs; a mistake throws InputError with the file and line of
// the key (a variant's keys in the study file, the base's keys in the base file).
#include <string>
#include <string_view>
#include <vector>

#include "tdem/scenario/scenario.hpp"

namespace tdem::study {

/// One system of the study: the base scenario with the variant's overrides applied.
struct VariantConfig {
  std::string name;   ///< plain name, unique; also the run folder's name
  std::string label;  ///< what it is, for tables (default: the name)
  /// the paper's system it plays: "A" (dense), "B" (loose), "C" (small uniform), or ""
  /// (default: its name when that is A, B or C); the findings compare these roles
  std::string role;
  int line = 0;  ///< line of its [[variant]] header
  scenario::Scenario scenario;
};

struct StudyConfig {
  std::string file;         ///< the study file as given ("<default study>" for the embedded one)
  std::string name;         ///< [study] name
  std::string description;  ///< [study] description
  int parallel = 0;         ///< systems run at once; 0 = automatic (cores, at most the systems)
  std::string base;         ///< the base scenario: a path, "<default scenario>" or "inline"
  std::string text;         ///< the study file's text (written to study.toml in the study folder)
  std::vector<VariantConfig> variants;

  const VariantConfig* by_role(std::string_view role) const;
};

/// Reads, parses and validates a study file; a base scenario file it names is read
/// relative to the study's folder.
StudyConfig load_study_file(const std::string& path);

/// The same from text: name is used in messages, base_dir resolves relative paths.
StudyConfig load_study_text(std::string_view text, const std::string& name,
                            const std::string& base_dir);

/// The embedded default study: the paper's three systems A, B, C (docs/HVC_STUDY.md).
std::string_view default_study_toml();

/// Name used for it in messages and outputs.
inline constexpr std::string_view kDefaultStudyName = "<default study>";

}  // namespace tdem::study
