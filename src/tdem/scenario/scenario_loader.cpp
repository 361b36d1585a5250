#include "tdem/scenario/scenario_loader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tdem/contact/contact_laws.hpp"
#include "tdem/core/error.hpp"
#include "tdem/scenario/contact_law_keys.hpp"
#include "tdem/scenario/particle_sources.hpp"
#include "tdem/scenario/scenario_builder.hpp"
#include "tdem/scenario/scenario_checks.hpp"
#include "tdem/scenario/scenario_limits.hpp"
#include "tdem/scenario/scenario_sections.hpp"
#include "tdem/scenario/scenario_stages.hpp"
#include "tdem/scenario/scenario_table.hpp"
#include "tdem/scenario/toml_reader.hpp"

namespace tdem::scenario {

int ScenarioConfig::material_index(const std::string& name) const {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == name) return static_cast<int>(i);
  return -1;
}

bool is_plain_name(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

void require_material(TableReader& r, const ScenarioConfig& cfg, const char* key,
                      const std::string& name) {
  if (cfg.material_index(name) >= 0) return;
  std::string defined;
  for (const auto& m : cfg.materials) defined += (defined.empty() ? "" : ", ") + m.name;
  r.fail(key, fmt::format("material \"{}\" is not defined; defined materials: {}", name,
                          defined.empty() ? "(none)" : defined));
}

namespace {

constexpr long kMaxLong = 9'000'000'000'000'000'000L;

void read_simulation(TableReader& r, SimulationConfig& s, bool has_stages) {
  s.dimension = static_cast<int>(r.integer("dimension", 3, 2, 3));
  const int dim = s.dimension;
  if (has_stages && r.has("duration"))
    r.fail("duration",
           "is not used when the scenario has [[stage]] blocks: each stage sets its own "
           "duration (remove this key)");
  if (!has_stages) s.duration = r.required_number("duration", Range::positive("duration"));
  if (!has_stages) s.duration_line = r.line_of("duration");
  s.dt = r.optional_number("dt", Range::positive("dt"));
  if (s.dt) s.dt_line = r.line_of("dt");
  s.dt_safety = r.number("dt_safety", 0.2, Range::left_open(0.0, 1.0, "dt_safety"));
  s.impact_speed = r.number("impact_speed", 1.0, Range::positive("impact_speed"));
  Vec3d g{};
  g[dim - 1] = -9.81;
  s.gravity = r.vector("gravity", dim, g);
  s.skin = r.number("skin", 0.0, Range::non_negative("skin"));
  const bool has_model = r.has("mass_model_2d"), has_thickness = r.has("thickness");
  if (dim == 3 && has_model) r.fail("mass_model_2d", "is only used when dimension = 2");
  if (dim == 3 && has_thickness) r.fail("thickness", "is only used when dimension = 2");
  const std::string model = r.choice("mass_model_2d", "sphere", {"sphere", "cylinder"});
  s.mass_model_2d = model == "cylinder" ? MassModel2D::cylinder : MassModel2D::sphere;
  if (s.mass_model_2d == MassModel2D::cylinder) {
    s.thickness = r.required_number("thickness", Range::positive("thickness"));
  } else if (has_thickness) {
    r.fail("thickness", "is only used with mass_model_2d = \"cylinder\"");
  }
  const std::string damping = r.choice("damping_model", "calibrated", {"calibrated", "liggghts"});
  s.damping_model = damping == "liggghts" ? DampingModel::liggghts : DampingModel::calibrated;
  s.rolling_resistance = r.boolean("rolling_resistance", false);
  s.seed = static_cast<std::uint64_t>(r.integer("seed", 1, 0, kMaxLong));
  if (s.dt && s.duration > 0.0 && s.duration / *s.dt > 1e12)
    r.fail("dt", fmt::format("{} s would take {:.3g} steps for duration = {} s; expected at "
                             "most 1e12 steps",
                             *s.dt, s.duration / *s.dt, s.duration));
}

void read_thermal(TableReader& r, ThermalConfig& t) {
  t.enabled = r.boolean("enabled", true);
  t.frictional_heat = r.boolean("frictional_heat", true);
  t.damping_heat = r.boolean("damping_heat", false);
  t.thermal_expansion = r.boolean("thermal_expansion", false);
  t.initial_temperature =
      r.number("initial_temperature", 300.0, Range::positive("initial_temperature"));
  t.reference_temperature = r.number("reference_temperature", t.initial_temperature,
                                     Range::positive("reference_temperature"));
  t.interval = static_cast<int>(r.integer("interval", 1, 1, 1'000'000'000));
  t.interval_line = r.line_of("interval");
  t.substep = r.boolean("substep", false);
  t.contact_radius_correction =
      r.optional_number("contact_radius_correction", Range::positive("E_real"));
  t.contact_radius_correction_line = r.line_of("contact_radius_correction");
  t.conduction = r.boolean("conduction", true);
}

Material read_material(TableReader& r) {
  Material m;
  m.name = r.required_string("name");
  if (!is_plain_name(m.name))
    r.fail("name",
           fmt::format("\"{}\" may only contain letters, digits, '_', '-' and '.'", m.name));
  m.contact_law = *read_contact_law(r, false, m.law_values);
  if (m.contact_law != 0 && r.has("restitution"))
    r.fail("restitution", fmt::format("does not belong to contact_law = \"{}\": its "
                                      "restitution follows from its stiffnesses",
                                      law_info(m.contact_law).name));
  m.density = r.number("density", m.density, Range::positive("rho"));
  m.youngs_modulus = r.number("youngs_modulus", m.youngs_modulus, Range::positive("E"));
  m.poisson_ratio = r.number("poisson_ratio", m.poisson_ratio, Range::open(-1.0, 0.5, "nu"));
  m.restitution = r.number("restitution", m.restitution, Range::left_open(0.0, 1.0, "e"));
  m.friction = r.number("friction", m.friction, Range::non_negative("mu"));
  m.rolling_friction =
      r.number("rolling_friction", m.rolling_friction, Range::non_negative("mu_r"));
  m.conductivity = r.number("conductivity", m.conductivity, Range::non_negative("k"));
  m.specific_heat = r.number("specific_heat", m.specific_heat, Range::positive("c"));
  m.expansion = r.number("expansion", m.expansion, Range::open(-1e-2, 1e-2, "alpha"));
  return m;
}

MaterialPairConfig read_material_pair(TableReader& r, const ScenarioConfig& cfg) {
  MaterialPairConfig p;
  p.line = r.line();
  const auto names = r.string_list("materials");
  if (names.size() != 2)
    r.fail("materials", "expected two material names, e.g. materials = [\"iron\", \"steel\"]");
  for (const auto& n : names) require_material(r, cfg, "materials", n);
  p.a = names[0];
  p.b = names[1];
  p.restitution = r.optional_number("restitution", Range::left_open(0.0, 1.0, "e"));
  p.friction = r.optional_number("friction", Range::non_negative("mu"));
  p.rolling_friction = r.optional_number("rolling_friction", Range::non_negative("mu_r"));
  p.contact_law = read_contact_law(r, true, p.law_values);
  bool any_law_value = false;
  for (double v : p.law_values) any_law_value = any_law_value || !std::isnan(v);
  if (!p.restitution && !p.friction && !p.rolling_friction && !p.contact_law && !any_law_value)
    r.fail("materials",
           "sets nothing; give restitution, friction, rolling_friction or contact_law");
  for (const auto& q : cfg.material_pairs)
    if ((q.a == p.a && q.b == p.b) || (q.a == p.b && q.b == p.a))
      r.fail("materials",
             fmt::format("the pair (\"{}\", \"{}\") is already set at line {}", p.a, p.b, q.line));
  return p;
}

/// Every pair of materials has one contact law with all its keys (MaterialTable::finalize
/// would refuse it later without file and line).
void check_contact_laws(const ScenarioConfig& cfg) {
  const int n = static_cast<int>(cfg.materials.size());
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b) {
      const Material& A = cfg.materials[a];
      const Material& B = cfg.materials[b];
      const MaterialPairConfig* pair = nullptr;
      for (const auto& p : cfg.material_pairs)
        if ((p.a == A.name && p.b == B.name) || (p.a == B.name && p.b == A.name)) pair = &p;
      const int law = pair && pair->contact_law ? *pair->contact_law : A.contact_law;
      const int line = pair ? pair->line : cfg.material_lines[b];
      if (!(pair && pair->contact_law) && A.contact_law != B.contact_law)
        throw InputError(cfg.file, line, "contact_law",
                         fmt::format("materials \"{}\" (\"{}\") and \"{}\" (\"{}\") use "
                                     "different contact laws; name the law of their contacts "
                                     "in a [[material_pair]] with contact_law",
                                     A.name, law_info(A.contact_law).name, B.name,
                                     law_info(B.contact_law).name));
      const LawInfo info = law_info(law);
      for (std::size_t k = 0; k < info.keys.size(); ++k) {
        const bool given = (pair && !std::isnan(pair->law_values[k])) ||
                           (A.contact_law == law && !std::isnan(A.law_values[k])) ||
                           (B.contact_law == law && !std::isnan(B.law_values[k])) ||
                           !std::isnan(info.keys[k].fallback);
        if (!given)
          throw InputError(cfg.file, line, std::string(info.keys[k].name),
                           fmt::format("is required for the contacts of \"{}\" and \"{}\" "
                                       "(contact_law = \"{}\"); give it in their "
                                       "[[material_pair]]",
                                       A.name, B.name, info.name));
      }
    }
}

Vec3d unit_vector(TableReader& r, const char* key, int dim) {
  Vec3d v = r.required_vector(key, dim);
  double len = 0.0;
  for (double c : v) len += c * c;
  len = std::sqrt(len);
  if (!(len > 0.0) || !std::isfinite(len)) r.fail(key, "must not be the zero vector");
  for (double& c : v) c /= len;
  return v;
}

WallConfig read_wall(TableReader& r, const ScenarioConfig& cfg, int index) {
  const int dim = cfg.dimension();
  WallConfig w;
  w.line = r.line();
  w.name = r.string("name", fmt::format("wall{}", index));
  if (!is_plain_name(w.name))
    r.fail("name",
           fmt::format("\"{}\" may only contain letters, digits, '_', '-' and '.'", w.name));
  for (const auto& o : cfg.walls)
    if (o.name == w.name)
      r.fail("name", fmt::format("wall \"{}\" is already defined at line {}", w.name, o.line));
  const std::string type = r.choice("type", "plane", {"plane", "cylinder"});
  w.point = r.required_vector("point", dim);
  if (type == "plane") {
    w.kind = WallKind::plane;
    w.normal = unit_vector(r, "normal", dim);
  } else {
    if (dim != 3) r.fail("type", "\"cylinder\" walls need dimension = 3");
    w.kind = WallKind::cylinder;
    w.normal = unit_vector(r, "axis", dim);
    w.radius = r.required_number("radius", Range::positive("radius"));
  }
  w.material = r.required_string("material");
  require_material(r, cfg, "material", w.material);
  w.velocity = r.vector("velocity", dim, Vec3d{});
  w.mass = r.number("mass", 0.0, Range::non_negative("mass"));
  if (w.kind == WallKind::cylinder && w.mass > 0.0)
    r.fail("mass", "only plane walls can be free rigid bodies (hammers)");
  const std::string thermal =
      r.choice("thermal", "adiabatic", {"adiabatic", "fixed_temperature", "heat_flux"});
  const bool has_t = r.has("temperature"), has_q = r.has("heat_flux");
  if (thermal == "fixed_temperature") {
    w.thermal = WallThermal::fixed_temperature;
    w.temperature = r.required_number("temperature", Range::positive("temperature"));
  } else if (has_t) {
    r.fail("temperature", "is only used with thermal = \"fixed_temperature\"");
  }
  if (thermal == "heat_flux") {
    w.thermal = WallThermal::heat_flux;
    w.heat_flux = r.required_number("heat_flux", Range::any("heat_flux"));
  } else if (has_q) {
    r.fail("heat_flux", "is only used with thermal = \"heat_flux\"");
  }
  return w;
}

/// Fails when an interval would make more than `most` outputs over `span` [s] (0 = unknown).
void check_count(TableReader& r, const char* key, double interval, double span, double most,
                 const char* what) {
  if (interval > 0.0 && span > 0.0 && span / interval > most)
    r.fail(key, fmt::format("{} s would write {:.3g} {} over {} s of coupled simulation; "
                            "expected {} >= {} s",
                            interval, span / interval, what, span, key, span / most));
}

/// [checks]: the health check's limits (docs/RELIABILITY.md); 0 switches a check off.
void read_checks(TableReader& r, const ScenarioConfig& cfg, HealthLimits& h) {
  h.max_overlap_ratio =
      r.number("max_overlap_ratio", h.max_overlap_ratio, Range::closed(0.0, 2.0, "ratio"));
  h.energy_growth = r.number("energy_growth", h.energy_growth, Range::closed(0.0, 1.0, "fraction"));
  if (h.energy_growth > 0.0 && h.energy_growth < 1e-8)
    r.fail("energy_growth", "expected 0 (off) or 1e-8 <= energy_growth <= 1");
  h.domain_margin = r.number("domain_margin", h.domain_margin, Range::non_negative("margin"));
  h.check_domain = r.boolean("check_domain", h.check_domain);
  h.interval = r.integer("interval", h.interval, 1, 1L << 40);
  if (r.has("domain_box")) {
    const int d = cfg.dimension();
    const auto b = r.number_list("domain_box", Range::any("coordinate"));
    if (static_cast<int>(b.size()) != 2 * d)
      r.fail("domain_box", fmt::format("expected {} numbers [min x, y{}, max x, y{}] in m", 2 * d,
                                       d == 3 ? ", z" : "", d == 3 ? ", z" : ""));
    std::array<double, 6> box{};
    for (int k = 0; k < d; ++k) {
      box[k] = b[k];
      box[3 + k] = b[d + k];
      if (!(b[d + k] > b[k])) r.fail("domain_box", "expected min < max on every axis");
    }
    h.domain_box = box;
  }
}

void read_output(TableReader& r, const ScenarioConfig& cfg, OutputConfig& o) {
  o.snapshot_interval = r.number("snapshot_interval", 0.0, Range::non_negative("interval"));
  o.vtk = r.boolean("vtk", true);
  o.energy_interval = r.number("energy_interval", 0.0, Range::non_negative("interval"));
  o.progress_interval = r.number("progress_interval", 2.0, Range::non_negative("interval"));
  o.probe_interval = r.number("probe_interval", 0.0, Range::non_negative("interval"));
  o.checkpoint_interval = r.number("checkpoint_interval", 600.0, Range::non_negative("interval"));
  o.checkpoint_steps = r.integer("checkpoint_steps", 0, 0, 1L << 40);
  o.checkpoint_samples = r.integer("checkpoint_samples", 0, 0, 1L << 40);
  const double span = coupled_time(cfg);
  check_count(r, "snapshot_interval", o.snapshot_interval, span, 1e5, "snapshots");
  check_count(r, "energy_interval", o.energy_interval, span, 1e6, "rows");
  check_count(r, "probe_interval", o.probe_interval, span, 1e6, "rows");
  o.relax_snapshots_per_decade = r.number("relax_snapshots_per_decade", 1.0,
                                          Range::closed(0.0, 100.0, "snapshots per decade"));
  if (r.is_string("fit_window")) {
    r.choice("fit_window", "rise", {"rise"});
    o.fit_rise = true;
    if (r.has("fit_rise_fractions")) {
      const auto f = r.number_list("fit_rise_fractions", Range::open(0.0, 1.0, "fraction"));
      if (f.size() != 2 || !(f[1] > f[0]))
        r.fail("fit_rise_fractions", "expected two fractions [lo, hi] with 0 < lo < hi < 1");
      o.fit_rise_fractions = {f[0], f[1]};
    }
  } else if (r.has("fit_window")) {
    if (r.has("fit_rise_fractions"))
      r.fail("fit_rise_fractions", "is only used with fit_window = \"rise\"");
    const auto w = r.number_list("fit_window", Range::non_negative("t"));
    if (w.size() != 2) r.fail("fit_window", "expected two times [t0, t1] [s], or \"rise\"");
    if (!(w[1] > w[0]))
      r.fail("fit_window", fmt::format("expected t0 < t1, got [{}, {}]", w[0], w[1]));
    if (const StageConfig* relax = last_relax_stage(cfg); relax && w[0] >= relax->duration)
      r.fail("fit_window",
             fmt::format("starts at {} s, but the last relax stage (\"{}\", line {}) lasts "
                         "{} s; the window is in seconds since that stage began",
                         w[0], relax->name, relax->line, relax->duration));
    o.fit_window = std::array<double, 2>{w[0], w[1]};
  } else if (r.has("fit_rise_fractions")) {
    r.fail("fit_rise_fractions", "is only used with fit_window = \"rise\"");
  }
}

/// Where a scenario's lexer stands between strings (non_ascii_outside_strings).
enum class TomlSpot {
  key,          ///< at the start of a line, in a key or a table header: quotes open keys
  value_start,  ///< after '=', '[' or ',': a quote opens a string
  bare,         ///< in a bare value (number, date, bool, or junk) up to a terminator
  after         ///< after a value: a quote here is junk, not a string
};

/// Index just past the string that starts with the quote at t[k], or std::string::npos
/// when non-ASCII text follows a backslash in it: toml++ skips the whitespace after a
/// line-ending backslash (in a multi-line string, line breaks too) with the failing test.
/// `line` counts the line breaks passed.
std::size_t skip_string(std::string_view t, std::size_t k, int& line) {
  const std::size_t n = t.size();
  const char quote = t[k];
  const std::string_view triple = quote == '"' ? std::string_view("\"\"\"") : "'''";
  const bool multi_line = t.substr(k, 3) == triple;
  const std::string_view delimiter = multi_line ? triple : t.substr(k, 1);
  const auto non_ascii = [&](std::size_t i) {
    return i < n && static_cast<unsigned char>(t[i]) >= 0x80;
  };
  k += delimiter.size();
  while (k < n && t.substr(k, delimiter.size()) != delimiter && (multi_line || t[k] != '\n')) {
    if (quote == '"' && t[k] == '\\') {
      const std::size_t escaped = ++k;
      while (k < n && (t[k] == ' ' || t[k] == '\t' || (multi_line && t[k] == '\r') ||
                       (multi_line && t[k] == '\n'))) {
        line += t[k] == '\n';
        ++k;
      }
      if (non_ascii(k)) return std::string::npos;
      if (k >= n || t[k] == '\n') return k;  // a one-line string broken by its escape
      if (k == escaped) ++k;                 // the escaped character
      continue;
    }
    line += t[k] == '\n';
    ++k;
  }
  if (k < n && t.substr(k, delimiter.size()) == delimiter) k += delimiter.size();
  while (multi_line && k < n && t[k] == quote) ++k;  // up to two quotes before the delimiter
  return k;
}

/// Line of the first byte >= 0x80 outside a string or a comment, 0 when there is none.
/// TOML allows non-ASCII characters only inside strings and comments, and toml++ 3.3
/// reaches __builtin_unreachable (undefined behaviour) on some of them elsewhere
/// (is_non_ascii_horizontal_whitespace, e.g. U+01DD after a number), so they are refused
/// before it sees them. Found by the fuzzer (tests/fuzz). The spots follow toml++: a bare
/// value runs to whitespace, ',', ']', '}', '#' or a line break, quotes inside it included
/// ("1(=\"..." is one broken token), and a quote opens a string only where one may begin.
int non_ascii_outside_strings(std::string_view t) {
  const auto bare_key_char = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.' || c == '[' || c == ']';
  };
  int line = 1;
  TomlSpot spot = TomlSpot::key;
  std::size_t k = 0;
  while (k < t.size()) {
    const char c = t[k];
    if (c == '\n') {
      ++line;
      spot = TomlSpot::key;
      ++k;
    } else if (c == '#') {  // a comment, to the end of the line
      while (k < t.size() && t[k] != '\n') ++k;
    } else if (static_cast<unsigned char>(c) >= 0x80) {
      return line;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      if (spot == TomlSpot::bare) spot = TomlSpot::after;
      ++k;
    } else if ((c == '"' || c == '\'') &&
               (spot == TomlSpot::key || spot == TomlSpot::value_start)) {
      k = skip_string(t, k, line);
      if (k == std::string::npos) return line;
      if (spot == TomlSpot::value_start) spot = TomlSpot::after;
    } else {
      if (c == ',' || c == '[') {
        spot = spot == TomlSpot::key ? TomlSpot::key : TomlSpot::value_start;
      } else if (c == '{') {
        spot = TomlSpot::key;
      } else if (c == ']' || c == '}') {
        spot = spot == TomlSpot::key ? TomlSpot::key : TomlSpot::after;
      } else if (c == '=' && spot != TomlSpot::bare) {
        spot = TomlSpot::value_start;
      } else if (spot != TomlSpot::key || !bare_key_char(c)) {
        spot = TomlSpot::bare;
      }
      ++k;
    }
  }
  return 0;
}

void check_text(std::string_view text, const std::string& name) {
  int line = 1;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const auto c = static_cast<unsigned char>(text[k]);
    if (c == '\n') ++line;
    if (c < 0x20 && c != '\n' && c != '\r' && c != '\t')
      throw InputError(name, line, "",
                       fmt::format("binary data (byte 0x{:02x}): this is not a TOML text file", c));
  }
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
    throw InputError(name, 1, "", "the file is empty");
  if (const int at = non_ascii_outside_strings(text); at > 0)
    throw InputError(name, at, "",
                     "syntax error: a non-ASCII character outside a string or comment (or "
                     "right after a backslash in a string); TOML keys, numbers and other "
                     "values are ASCII (quote the text, or remove it)");
}

}  // namespace

toml::table parse_toml_text(std::string_view text, const std::string& name) {
  check_text(text, name);
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(name));
  } catch (const toml::parse_error& e) {
    throw InputError(name, static_cast<int>(e.source().begin.line), "",
                     fmt::format("syntax error: {}", e.description()));
  }
  if (root.empty()) throw InputError(name, 1, "", "the file contains no settings (only comments)");
  return root;
}

std::string read_text_file(const std::string& path, const char* what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, 0, "", fmt::format("no such {}", what));
  if (fs::is_directory(path, ec))
    throw InputError(path, 0, "", fmt::format("is a directory, not a {}", what));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", fmt::format("cannot open the {} for reading", what));
  // read in chunks up to the limit: a device or pipe (/dev/zero) must not fill the memory
  std::string text;
  std::array<char, 1 << 16> chunk;
  while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) {
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxScenarioFileBytes)
      throw InputError(path, 0, "",
                       fmt::format("the {} is larger than {} bytes ({}); this is not a scenario",
                                   what, kMaxScenarioFileBytes,
                                   format_bytes(static_cast<double>(kMaxScenarioFileBytes))));
  }
  return text;
}

Scenario load_scenario_text(std::string_view text, const std::string& name,
                            const std::string& base_dir, const LoadLimits& limits) {
  const toml::table root = parse_toml_text(text, name);
  return load_scenario_table(root, name, base_dir, limits);
}

Scenario load_scenario_table(const toml::table& root, const std::string& name,
                             const std::string& base_dir, const LoadLimits& limits) {
  Scenario s;
  s.limits = limits;
  ScenarioConfig& cfg = s.config;
  cfg.file = name;
  cfg.base_dir = base_dir;
  TableReader top(root, name, "");
  const toml::table* sim = top.table("simulation");
  if (!sim)
    throw InputError(name, 1, "simulation",
                     "missing section [simulation] (needs at least duration)");
  TableReader sim_reader(*sim, name, "simulation");
  const toml::node* stage_node = root.get("stage");
  read_simulation(sim_reader, cfg.simulation, stage_node && stage_node->is_array());
  sim_reader.finish();

  if (const toml::table* th = top.table("thermal")) {
    TableReader r(*th, name, "thermal");
    read_thermal(r, cfg.thermal);
    r.finish();
  }
  for (const toml::table* t : top.table_array("material")) {
    TableReader r(*t, name, "material");
    Material m = read_material(r);
    if (const int k = cfg.material_index(m.name); k >= 0)
      r.fail("name", fmt::format("material \"{}\" is already defined at line {}", m.name,
                                 cfg.material_lines[k]));
    r.finish();
    cfg.materials.push_back(m);
    cfg.material_lines.push_back(r.line());
  }
  if (cfg.materials.empty())
    throw InputError(name, 1, "material",
                     "no material defined; add at least one [[material]] with a name");
  for (const toml::table* t : top.table_array("material_pair")) {
    TableReader r(*t, name, "material_pair");
    cfg.material_pairs.push_back(read_material_pair(r, cfg));
    r.finish();
  }
  check_contact_laws(cfg);
  for (const toml::table* t : top.table_array("wall")) {
    TableReader r(*t, name, "wall");
    cfg.walls.push_back(read_wall(r, cfg, static_cast<int>(cfg.walls.size())));
    r.finish();
  }
  for (const toml::table* t : top.table_array("particles")) {
    TableReader r(*t, name, "particles");
    cfg.particle_blocks.push_back(read_particle_block(r, cfg));
    r.finish();
  }
  if (cfg.particle_blocks.empty())
    throw InputError(name, 1, "particles", "no particles; add at least one [[particles]] block");
  for (const toml::table* t : top.table_array("region")) {
    TableReader r(*t, name, "region");
    cfg.regions.push_back(read_region(r, cfg));
    r.finish();
  }
  for (const toml::table* t : top.table_array("stage")) {
    TableReader r(*t, name, "stage");
    StageContactOverride contact;
    cfg.stages.push_back(read_stage(r, cfg, contact));
    cfg.stage_contact.push_back(contact);
    r.finish();
  }
  cfg.stages_given = !cfg.stages.empty();
  if (!cfg.stages_given) {
    cfg.stages.push_back(implicit_run_stage(cfg.simulation.duration));
    cfg.stage_contact.emplace_back();
  }
  for (const toml::table* t : top.table_array("probe")) {
    TableReader r(*t, name, "probe");
    cfg.probes.push_back(read_probe(r, cfg));
    r.finish();
  }
  if (const toml::table* out = top.table("output")) {
    TableReader r(*out, name, "output");
    read_output(r, cfg, cfg.output);
    r.finish();
  }
  if (const toml::table* checks = top.table("checks")) {
    TableReader r(*checks, name, "checks");
    read_checks(r, cfg, cfg.checks);
    r.finish();
  }
  top.finish();

  check_planned_particles(s);
  for (std::size_t b = 0; b < cfg.particle_blocks.size(); ++b) {
    const int block = static_cast<int>(b);
    const bool from_file = planned_particle_count(cfg.particle_blocks[b]) < 0;
    if (from_file) check_data_file(s, block);
    generate_block_particles(s, block);
    if (from_file) check_generated_particles(s, block);
  }
  apply_regions(s);
  check_particle_values(s);
  check_particles(s);
  check_time_step(s, choose_time_step(s));
  return s;
}

Scenario load_scenario_file(const std::string& path) {
  const std::string text = read_text_file(path, "scenario file");
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return load_scenario_text(text, path, parent.empty() ? "." : parent.string());
}

}  // namespace tdem::scenario
