#include "tdem/study/study_config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <optional>

#include "tdem/core/error.hpp"
#include "tdem/scenario/default_scenario.hpp"
#include "tdem/scenario/scenario_sections.hpp"
#include "tdem/scenario/scenario_table.hpp"
#include "tdem/scenario/toml_reader.hpp"

namespace tdem::study {

namespace fs = std::filesystem;
using scenario::Range;
using scenario::TableReader;

const VariantConfig* StudyConfig::by_role(std::string_view role) const {
  for (const VariantConfig& v : variants)
    if (v.role == role) return &v;
  return nullptr;
}

namespace {

/// Sections of a scenario a variant may override.
constexpr std::string_view kTables[] = {"simulation", "thermal", "output"};
/// Arrays of tables whose elements a variant names (by `name`).
constexpr std::string_view kNamedArrays[] = {"material", "wall", "stage", "probe"};
/// Arrays of tables whose elements a variant addresses by position.
constexpr std::string_view kPositionalArrays[] = {"material_pair", "particles", "region"};
/// Keys of an override table that steer the merge and are not copied.
constexpr std::string_view kReplace = "replace", kUnset = "unset";

/// Where the base scenario's text comes from.
struct BaseSource {
  std::string text;  ///< the scenario text (the study's own text for an inline base)
  std::string name;  ///< its name in messages
  std::string dir;   ///< folder its relative paths resolve against
  bool inline_base = false;
};

/// A fresh, owned copy of the base scenario table (parsed again: toml++ copies drop the
/// source lines that messages need, moves keep them).
toml::table fresh_base(const BaseSource& b) {
  toml::table root = scenario::parse_toml_text(b.text, b.name);
  if (!b.inline_base) return root;
  return std::move(*root["base"].as_table());
}

/// InputError with " (variant "NAME")" added to its message.
[[noreturn]] void rethrow_in_variant(const InputError& e, const std::string& variant) {
  const std::string prefix = InputError(e.file(), e.line(), e.key(), "").what();
  std::string message = e.what();
  if (message.rfind(prefix, 0) == 0) message = message.substr(prefix.size());
  throw InputError(e.file(), e.line(), e.key(),
                   fmt::format("{} (variant \"{}\")", message, variant));
}

/// The names the loader gives the elements of a named array (explicit, or its defaults:
/// a stage's type, then type2, type3, ...; wall0, wall1, ...; probe0, probe1, ...).
std::vector<std::string> element_names(std::string_view section, const toml::array& arr) {
  std::vector<std::string> names;
  for (std::size_t k = 0; k < arr.size(); ++k) {
    const toml::table* t = arr[k].as_table();
    std::optional<std::string> name;
    if (t) name = (*t)["name"].value<std::string>();
    if (!name) {
      if (section == "stage") {
        const std::string type = t ? (*t)["type"].value_or(std::string("run")) : "run";
        std::string fallback = type;
        auto taken = [&](const std::string& n) {
          for (const auto& m : names)
            if (m == n) return true;
          return false;
        };
        for (int j = 2; taken(fallback); ++j) fallback = fmt::format("{}{}", type, j);
        name = fallback;
      } else if (section == "wall") {
        name = fmt::format("wall{}", k);
      } else if (section == "probe") {
        name = fmt::format("probe{}", k);
      } else {
        name = "";
      }
    }
    names.push_back(*name);
  }
  return names;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + ("\"" + n + "\"");
  return out.empty() ? "(none)" : out;
}

/// Applies one override table to its target: `replace = true` empties the target first,
/// `unset = [...]` removes keys from it, every other key replaces or adds the target's.
void apply_override(toml::table& target, toml::table& over, const std::string& file,
                    const std::string& path) {
  TableReader r(over, file, path);
  const bool replace = r.boolean(kReplace, false);
  std::vector<std::string> unset;
  if (r.has(kUnset)) unset = r.string_list(kUnset);
  if (replace && !unset.empty())
    r.fail(kUnset, "is not used with replace = true (the whole table is replaced)");
  if (replace) target.clear();
  for (const std::string& key : unset) {
    if (key == kReplace || key == kUnset)
      r.fail(kUnset, fmt::format("\"{}\" steers the override; it is not a scenario key", key));
    if (!target.contains(key))
      r.fail(kUnset, fmt::format("\"{}\" is not set in the base, so it cannot be unset", key));
    if (over.contains(key))
      r.fail(kUnset, fmt::format("\"{}\" is both unset and set here; give one of the two", key));
    target.erase(key);
  }
  for (auto&& [key, value] : over) {
    if (key.str() == kReplace || key.str() == kUnset) continue;
    target.insert_or_assign(key, std::move(value));
  }
}

/// Applies the [variant.<section>] or [[variant.<section>]] overrides of one variant to
/// the base table.
void apply_section(toml::table& base, toml::table& variant, std::string_view section,
                   const std::string& file, const BaseSource& src) {
  const std::string path = "variant." + std::string(section);
  toml::node* node = variant.get(section);
  if (!node) return;
  const bool is_table_section =
      std::find(std::begin(kTables), std::end(kTables), section) != std::end(kTables);
  if (is_table_section) {
    toml::table* over = node->as_table();
    if (!base.contains(section)) base.insert(section, toml::table{});
    toml::table* target = base[section].as_table();
    if (!target)
      throw InputError(src.name, 0, std::string(section), "is not a table in the base scenario");
    apply_override(*target, *over, file, path);
    return;
  }
  toml::array* overs = node->as_array();
  toml::array* targets = base[section].as_array();
  const std::size_t base_count = targets ? targets->size() : 0;
  const bool named = std::find(std::begin(kNamedArrays), std::end(kNamedArrays), section) !=
                     std::end(kNamedArrays);
  const std::vector<std::string> names =
      named && targets ? element_names(section, *targets) : std::vector<std::string>{};
  std::vector<std::pair<std::string, int>> changed;  // names this variant changes, lines
  for (std::size_t k = 0; k < overs->size(); ++k) {
    toml::table* over = (*overs)[k].as_table();
    TableReader r(*over, file, path);
    std::size_t index = k;
    if (named) {
      if (!r.has("name"))
        r.fail("name", fmt::format("is required: the name of the base's [[{}]] that this "
                                   "changes; the base has {}",
                                   section, join(names)));
      const std::string name = r.required_string("name");
      index = base_count;
      for (std::size_t j = 0; j < names.size(); ++j)
        if (names[j] == name) index = j;
      if (index == base_count)
        r.fail("name", fmt::format("the base scenario ({}) has no [[{}]] named \"{}\"; it has {}",
                                   src.name, section, name, join(names)));
      for (const auto& [earlier, line] : changed)
        if (earlier == name)
          r.fail("name", fmt::format("[[{}]] \"{}\" is already changed by this variant at line {}",
                                     section, name, line));
      changed.emplace_back(name, r.line());
    } else if (k >= base_count) {
      throw InputError(file, r.line(), path,
                       fmt::format("this is [[{}]] number {} of the variant, but the base "
                                   "scenario ({}) has {}; a variant changes the base's blocks "
                                   "in order and cannot add one",
                                   path, k + 1, src.name, base_count));
    }
    apply_override(*(*targets)[index].as_table(), *over, file, path);
  }
}

VariantConfig read_variant(TableReader& vr, toml::table& variant, const StudyConfig& study,
                           const BaseSource& src) {
  VariantConfig v;
  v.line = vr.line();
  v.name = vr.required_string("name");
  if (!scenario::is_plain_name(v.name))
    vr.fail("name", fmt::format("\"{}\" may only contain letters, digits, '_', '-' and '.' (it "
                                "names the system's run folder)",
                                v.name));
  for (const VariantConfig& o : study.variants)
    if (o.name == v.name)
      vr.fail("name", fmt::format("variant \"{}\" is already defined at line {}", v.name, o.line));
  v.label = vr.string("label", v.name);
  const std::string fallback = v.name == "A" || v.name == "B" || v.name == "C" ? v.name : "";
  if (vr.has("role")) {
    v.role = vr.choice("role", "A", {"A", "B", "C"});
  } else {
    v.role = fallback;
  }
  for (const VariantConfig& o : study.variants)
    if (!v.role.empty() && o.role == v.role)
      vr.fail(vr.has("role") ? "role" : "name",
              fmt::format("role \"{}\" is already played by variant \"{}\" (line {})", v.role,
                          o.name, o.line));
  for (std::string_view s : kTables) vr.table(s);
  for (std::string_view s : kNamedArrays) vr.table_array(s);
  for (std::string_view s : kPositionalArrays) vr.table_array(s);
  vr.finish();

  toml::table base = fresh_base(src);
  try {
    for (std::string_view s : kTables) apply_section(base, variant, s, study.file, src);
    for (std::string_view s : kNamedArrays) apply_section(base, variant, s, study.file, src);
    for (std::string_view s : kPositionalArrays) apply_section(base, variant, s, study.file, src);
    v.scenario = scenario::load_scenario_table(base, src.name, src.dir);
  } catch (const InputError& e) {
    rethrow_in_variant(e, v.name);
  }
  return v;
}

BaseSource read_base(TableReader& top, const std::string& name, const std::string& base_dir,
                     std::string_view text) {
  const toml::table* base = top.table("base");
  if (!base)
    throw InputError(name, 1, "base",
                     "missing section [base]: give scenario = \"FILE\", default = true, or the "
                     "scenario's tables inline ([base.simulation], [[base.material]], ...)");
  TableReader r(*base, name, "base");
  BaseSource src;
  const bool has_file = r.has("scenario"), has_default = r.has("default");
  if (has_file && has_default)
    r.fail("default", "give either scenario = \"FILE\" or default = true");
  if (has_file || has_default) {
    for (auto&& [k, v] : *base)
      if (k.str() != "scenario" && k.str() != "default")
        r.fail(k.str(), fmt::format("the base scenario comes from {}; inline scenario tables are "
                                    "not used with it",
                                    has_file ? "its file" : "the embedded default"));
  }
  if (has_file) {
    const std::string file = r.required_string("scenario");
    const fs::path path = fs::path(file).is_absolute() ? fs::path(file) : fs::path(base_dir) / file;
    src.name = path.lexically_normal().string();
    try {
      src.text = scenario::read_text_file(src.name, "scenario file");
    } catch (const InputError& e) {
      r.fail("scenario", fmt::format("{}: {}", src.name, e.what()));
    }
    const fs::path parent = path.parent_path();
    src.dir = parent.empty() ? "." : parent.string();
  } else if (has_default) {
    if (!r.boolean("default", false))
      r.fail("default", "set default = true (the embedded default scenario) or give a scenario");
    src.name.assign(scenario::kDefaultScenarioName.data(), scenario::kDefaultScenarioName.size());
    const std::string_view def = scenario::default_scenario_toml();
    src.text.assign(def.data(), def.size());
    src.dir.assign(1, '.');
  } else {
    src.inline_base = true;
    src.name = name;
    src.text = std::string(text);
    src.dir = base_dir;
  }
  return src;
}

}  // namespace

StudyConfig load_study_text(std::string_view text, const std::string& name,
                            const std::string& base_dir) {
  const toml::table root = scenario::parse_toml_text(text, name);
  StudyConfig study;
  study.file = name;
  study.text = std::string(text);
  TableReader top(root, name, "");
  if (const toml::table* st = top.table("study")) {
    TableReader r(*st, name, "study");
    const std::string stem = fs::path(name).stem().string();
    study.name = r.string("name", scenario::is_plain_name(stem) ? stem : "study");
    if (!scenario::is_plain_name(study.name))
      r.fail("name",
             fmt::format("\"{}\" may only contain letters, digits, '_', '-' and '.'", study.name));
    study.description = r.string("description", "");
    study.parallel = static_cast<int>(r.integer("parallel", 0, 0, 256));
    r.finish();
  } else {
    study.name = "study";
  }
  const BaseSource src = read_base(top, name, base_dir, text);
  study.base = src.inline_base ? "inline" : src.name;
  const std::vector<const toml::table*> variants = top.table_array("variant");
  top.finish();
  if (variants.empty())
    throw InputError(name, 1, "variant",
                     "no variants; add at least one [[variant]] with a name (a variant with "
                     "no overrides runs the base as it is)");
  // the base on its own first: its mistakes are reported against its own lines
  scenario::load_scenario_table(fresh_base(src), src.name, src.dir);
  for (std::size_t k = 0; k < variants.size(); ++k) {
    // each variant moves its override nodes out of a fresh parse of the study
    toml::table fresh = scenario::parse_toml_text(text, name);
    toml::table& variant = *(*fresh["variant"].as_array())[k].as_table();
    TableReader vr(variant, name, "variant");
    study.variants.push_back(read_variant(vr, variant, study, src));
  }
  return study;
}

StudyConfig load_study_file(const std::string& path) {
  const std::string text = scenario::read_text_file(path, "study file");
  const fs::path parent = fs::path(path).parent_path();
  return load_study_text(text, path, parent.empty() ? "." : parent.string());
}

}  // namespace tdem::study
