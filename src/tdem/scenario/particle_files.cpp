#include "tdem/scenario/particle_files.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "tdem/core/error.hpp"
#include "tdem/scenario/particle_sources.hpp"

namespace tdem::scenario {

namespace {

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(std::string_view line, char sep) {
  std::vector<std::string> out;
  if (sep == ' ') {
    std::istringstream in{std::string(line)};
    std::string w;
    while (in >> w) out.push_back(w);
    return out;
  }
  std::size_t start = 0;
  while (true) {
    const auto k = line.find(sep, start);
    out.emplace_back(trim(line.substr(start, k == std::string_view::npos ? k : k - start)));
    if (k == std::string_view::npos) break;
    start = k + 1;
  }
  return out;
}

std::optional<double> parse_number(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double x = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty() || !std::isfinite(x))
    return std::nullopt;
  return x;
}

struct TextFile {
  std::string path;
  std::vector<std::string> lines;
};

TextFile read_lines(const Scenario& s, int block) {
  const ParticleBlockConfig& b = s.config.particle_blocks[block];
  std::ifstream in(b.path, std::ios::binary);
  if (!in)
    throw InputError(s.config.file, b.file_line, "particles.file",
                     fmt::format("cannot open \"{}\" (resolved to \"{}\")", b.file, b.path));
  TextFile f{b.path, {}};
  std::string line;
  while (std::getline(in, line)) {
    if (line.find('\0') != std::string::npos)
      throw InputError(f.path, static_cast<int>(f.lines.size()) + 1, "",
                       "binary data: this is not a text file");
    f.lines.push_back(line);
  }
  return f;
}

double field(const TextFile& f, int line, const std::vector<std::string>& row, int column,
             const std::string& name) {
  const auto x = parse_number(row[column]);
  if (!x)
    throw InputError(f.path, line, name, fmt::format("\"{}\" is not a finite number", row[column]));
  if (std::abs(*x) > 1e100)
    throw InputError(f.path, line, name, fmt::format("{} is too large", *x));
  return *x;
}

int material_by_name(const Scenario& s, const TextFile& f, int line, const std::string& name,
                     const char* key) {
  const int m = s.config.material_index(name);
  if (m < 0) {
    std::string defined;
    for (const auto& mat : s.config.materials) defined += (defined.empty() ? "" : ", ") + mat.name;
    throw InputError(
        f.path, line, key,
        fmt::format("material \"{}\" is not defined; defined materials: {}", name, defined));
  }
  return m;
}

void check_particle(const Scenario& s, const TextFile& f, int line, const ParticleSpec& p,
                    const char* block_key) {
  if (!(p.radius > 0.0))
    throw InputError(f.path, line, "radius",
                     fmt::format("{} is out of range; expected radius > 0", p.radius));
  if (!(p.temperature > 0.0))
    throw InputError(f.path, line, "temperature",
                     fmt::format("{} is out of range; expected temperature > 0", p.temperature));
  if (p.material < 0)
    throw InputError(s.config.file, s.config.particle_blocks[p.block].line, block_key,
                     fmt::format("\"{}\" names no material for line {}: give material = ... in "
                                 "the block or a material column",
                                 f.path, line));
}

}  // namespace

void read_csv_particles(Scenario& s, int block) {
  const int dim = s.config.dimension();
  const TextFile f = read_lines(s, block);
  std::size_t k = 0;
  auto skip = [&] {
    while (k < f.lines.size() && (trim(f.lines[k]).empty() || trim(f.lines[k]).front() == '#')) ++k;
  };
  skip();
  if (k == f.lines.size()) throw InputError(f.path, 1, "", "the CSV file is empty (no header)");
  const int header_line = static_cast<int>(k) + 1;
  const auto header = split(f.lines[k++], ',');
  const std::vector<std::string> used =
      dim == 3
          ? std::vector<std::string>{"x",  "y",  "z",           "radius",  "vx",
                                     "vy", "vz", "temperature", "material"}
          : std::vector<std::string>{"x", "y", "radius", "vx", "vy", "temperature", "material"};
  const std::vector<std::string> ignored =
      dim == 3 ? std::vector<std::string>{"id", "wx", "wy", "wz", "heat_rate"}
               : std::vector<std::string>{"id", "w", "heat_rate"};
  std::map<std::string, int> col;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string& h = header[c];
    const bool is_used = std::find(used.begin(), used.end(), h) != used.end();
    const bool is_ignored = std::find(ignored.begin(), ignored.end(), h) != ignored.end();
    if (!is_used && !is_ignored) {
      std::string accepted;
      for (const auto& u : used) accepted += (accepted.empty() ? "" : ", ") + u;
      throw InputError(f.path, header_line, h,
                       fmt::format("unknown column for dimension = {}; accepted: {} (and {} "
                                   "columns of tdem snapshots, ignored)",
                                   dim, accepted, fmt::join(ignored, ", ")));
    }
    if (col.count(h)) throw InputError(f.path, header_line, h, "column appears twice");
    col[h] = static_cast<int>(c);
  }
  for (const char* need : {"x", "y", "z", "radius"}) {
    if (dim == 2 && std::string_view(need) == "z") continue;
    if (!col.count(need))
      throw InputError(f.path, header_line, need, "required column is missing from the header");
  }
  const char* vnames[3] = {"vx", "vy", "vz"};
  const char* xnames[3] = {"x", "y", "z"};
  long entry = 0;
  for (; k < f.lines.size(); ++k) {
    const std::string_view text = trim(f.lines[k]);
    if (text.empty() || text.front() == '#') continue;
    const int line = static_cast<int>(k) + 1;
    const auto row = split(text, ',');
    if (row.size() != header.size())
      throw InputError(f.path, line, "",
                       fmt::format("{} fields, but the header has {}", row.size(), header.size()));
    ParticleSpec p = block_defaults(s, block);
    for (int d = 0; d < dim; ++d) {
      p.x[d] = field(f, line, row, col[xnames[d]], xnames[d]);
      if (col.count(vnames[d])) p.v[d] = field(f, line, row, col[vnames[d]], vnames[d]);
    }
    p.radius = field(f, line, row, col["radius"], "radius");
    if (col.count("temperature"))
      p.temperature = field(f, line, row, col["temperature"], "temperature");
    if (col.count("material"))
      p.material = material_by_name(s, f, line, row[col["material"]], "material");
    p.entry = entry++;
    p.line = line;
    check_particle(s, f, line, p, "particles.material");
    s.particles.push_back(p);
  }
  if (entry == 0) throw InputError(f.path, header_line, "", "no particle rows after the header");
}

void read_lammps_dump_particles(Scenario& s, int block) {
  const int dim = s.config.dimension();
  const ParticleBlockConfig& b = s.config.particle_blocks[block];
  const TextFile f = read_lines(s, block);
  std::size_t start = f.lines.size();
  for (std::size_t k = 0; k < f.lines.size(); ++k)
    if (trim(f.lines[k]).starts_with("ITEM: TIMESTEP")) start = k;
  if (start == f.lines.size())
    throw InputError(f.path, 1, "", "no \"ITEM: TIMESTEP\": this is not a LAMMPS text dump");
  auto need = [&](std::size_t k, const char* what) -> std::string_view {
    if (k >= f.lines.size())
      throw InputError(f.path, static_cast<int>(f.lines.size()), "",
                       fmt::format("the file ends before {} of the last timestep", what));
    return trim(f.lines[k]);
  };
  std::size_t k = start + 2;  // past the timestep value
  if (!need(k, "ITEM: NUMBER OF ATOMS").starts_with("ITEM: NUMBER OF ATOMS"))
    throw InputError(f.path, static_cast<int>(k) + 1, "", "expected \"ITEM: NUMBER OF ATOMS\"");
  const auto n_atoms = parse_number(need(k + 1, "the number of atoms"));
  if (!n_atoms || *n_atoms < 0 || *n_atoms != std::floor(*n_atoms) || *n_atoms > 1e8)
    throw InputError(f.path, static_cast<int>(k) + 2, "", "expected the number of atoms");
  k += 2;
  double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
  if (need(k, "ITEM: BOX BOUNDS").starts_with("ITEM: BOX BOUNDS")) {
    for (int d = 0; d < 3; ++d) {
      const auto bounds = split(need(k + 1 + d, "the box bounds"), ' ');
      const auto a = bounds.size() >= 2 ? parse_number(bounds[0]) : std::nullopt;
      const auto c = bounds.size() >= 2 ? parse_number(bounds[1]) : std::nullopt;
      if (!a || !c)
        throw InputError(f.path, static_cast<int>(k + 2 + d), "", "expected two box bounds");
      lo[d] = *a;
      hi[d] = *c;
    }
    k += 4;
  }
  const std::string_view atoms = need(k, "ITEM: ATOMS");
  if (!atoms.starts_with("ITEM: ATOMS"))
    throw InputError(f.path, static_cast<int>(k) + 1, "", "expected \"ITEM: ATOMS ...\"");
  const int header_line = static_cast<int>(k) + 1;
  const auto names = split(atoms.substr(11), ' ');
  std::map<std::string, int> col;
  for (std::size_t c = 0; c < names.size(); ++c) col[names[c]] = static_cast<int>(c);
  auto find = [&](std::initializer_list<const char*> options) -> std::pair<int, std::string> {
    for (const char* o : options)
      if (col.count(o)) return {col[o], o};
    return {-1, ""};
  };
  const std::pair<int, std::string> xcol[3] = {find({"x", "xu", "xs"}), find({"y", "yu", "ys"}),
                                               find({"z", "zu", "zs"})};
  for (int d = 0; d < dim; ++d)
    if (xcol[d].first < 0)
      throw InputError(f.path, header_line, "ITEM: ATOMS",
                       fmt::format("no {} column (x, xu or xs)", "xyz"[d]));
  const auto rcol = find({"radius", "diameter"});
  if (rcol.first < 0)
    throw InputError(f.path, header_line, "ITEM: ATOMS", "no radius (or diameter) column");
  const auto tcol = find({"temperature", "f_Temp[0]", "f_Temp"});
  const auto type_col = find({"type"});
  const auto id_col = find({"id"});
  if (!b.types.empty() && type_col.first < 0)
    throw InputError(f.path, header_line, "ITEM: ATOMS",
                     "particles.types is given but the dump has no type column");
  const std::pair<int, std::string> vcol[3] = {find({"vx"}), find({"vy"}), find({"vz"})};

  std::vector<std::pair<double, ParticleSpec>> read;
  const auto n = static_cast<std::size_t>(*n_atoms);
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t at = k + 1 + a;
    const int line = static_cast<int>(at) + 1;
    if (at >= f.lines.size())
      throw InputError(
          f.path, static_cast<int>(f.lines.size()), "",
          fmt::format("the last timestep lists {} atoms but the file ends after {}", n, a));
    const auto row = split(f.lines[at], ' ');
    if (row.size() != names.size())
      throw InputError(
          f.path, line, "",
          fmt::format("{} fields, but ITEM: ATOMS names {}", row.size(), names.size()));
    ParticleSpec p = block_defaults(s, block);
    for (int d = 0; d < dim; ++d) {
      double x = field(f, line, row, xcol[d].first, xcol[d].second);
      if (xcol[d].second.back() == 's') x = lo[d] + x * (hi[d] - lo[d]);
      p.x[d] = x;
      if (vcol[d].first >= 0) p.v[d] = field(f, line, row, vcol[d].first, vcol[d].second);
    }
    p.radius = field(f, line, row, rcol.first, rcol.second);
    if (rcol.second == "diameter") p.radius *= 0.5;
    if (tcol.first >= 0) p.temperature = field(f, line, row, tcol.first, tcol.second);
    if (!b.types.empty()) {
      const double t = field(f, line, row, type_col.first, "type");
      if (t < 1 || t > static_cast<double>(b.types.size()) || t != std::floor(t))
        throw InputError(
            f.path, line, "type",
            fmt::format("type {} has no material: particles.types names {}", t, b.types.size()));
      p.material = s.config.material_index(b.types[static_cast<std::size_t>(t) - 1]);
    }
    p.line = line;
    check_particle(s, f, line, p, "particles.material");
    const double id =
        id_col.first >= 0 ? field(f, line, row, id_col.first, "id") : static_cast<double>(a);
    read.emplace_back(id, p);
  }
  if (read.empty()) throw InputError(f.path, header_line, "", "the last timestep has no atoms");
  std::stable_sort(read.begin(), read.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  long entry = 0;
  for (auto& [id, p] : read) {
    p.entry = entry++;
    s.particles.push_back(p);
  }
}

}  // namespace tdem::scenario
