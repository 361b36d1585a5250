#include "tdem/scenario/toml_reader.hpp"

#include <fmt/format.h>

#include <cmath>

#include "tdem/core/error.hpp"

namespace tdem::scenario {

bool Range::contains(double x) const {
  const bool above = lo_inclusive ? x >= lo : x > lo;
  const bool below = hi_inclusive ? x <= hi : x < hi;
  return above && below;
}

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  const char* lo_op = lo_inclusive ? "<=" : "<";
  const char* hi_op = hi_inclusive ? "<=" : "<";
  if (has_lo && has_hi) return fmt::format("{} {} {} {} {}", lo, lo_op, symbol, hi_op, hi);
  if (has_lo) return fmt::format("{} {} {}", symbol, lo_inclusive ? ">=" : ">", lo);
  if (has_hi) return fmt::format("{} {} {}", symbol, hi_op, hi);
  return fmt::format("{} a finite number", symbol);
}

std::string describe_type(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time:
      return "a date/time";
    default:
      return "nothing";
  }
}

int node_line(const toml::node& node) {
  return static_cast<int>(node.source().begin.line);
}

TableReader::TableReader(const toml::table& table, std::string file, std::string path)
    : m_table(table), m_file(std::move(file)), m_path(std::move(path)) {}

int TableReader::line() const {
  const int l = node_line(m_table);
  if (l > 0) return l;
  int first = 0;
  for (auto&& [k, v] : m_table) {
    const int kl = static_cast<int>(k.source().begin.line);
    if (kl > 0 && (first == 0 || kl < first)) first = kl;
  }
  return first;
}

int TableReader::line_of(std::string_view key) const {
  if (const toml::node* n = m_table.get(key)) {
    if (const int l = node_line(*n); l > 0) return l;
  }
  return line();
}

std::string TableReader::qualified(std::string_view key) const {
  if (m_path.empty()) return std::string(key);
  return m_path + "." + std::string(key);
}

const std::string& TableReader::file_of(std::string_view key) const {
  // a table merged from several files (a study variant over its base scenario) keeps
  // each node's own source
  if (const toml::node* n = m_table.get(key); n && n->source().path) return *n->source().path;
  if (m_table.source().path) return *m_table.source().path;
  return m_file;
}

void TableReader::fail(std::string_view key, const std::string& message) const {
  throw InputError(file_of(key), line_of(key), qualified(key), message);
}

void TableReader::fail_at(int line, std::string_view key, const std::string& message) const {
  throw InputError(file_of(key), line, qualified(key), message);
}

const toml::node* TableReader::get(std::string_view key) {
  m_known.emplace(key);
  return m_table.get(key);
}

bool TableReader::has(std::string_view key) {
  return get(key) != nullptr;
}

bool TableReader::is_string(std::string_view key) {
  const toml::node* n = get(key);
  return n && n->is_string();
}

double TableReader::to_number(std::string_view key, const toml::node& node,
                              const Range& range) const {
  double x = 0.0;
  if (const auto* f = node.as_floating_point()) {
    x = f->get();
  } else if (const auto* i = node.as_integer()) {
    x = static_cast<double>(i->get());
  } else {
    fail_at(node_line(node), key, "expected a number, got " + describe_type(node));
  }
  if (!std::isfinite(x))
    fail_at(node_line(node), key,
            fmt::format("{} is not a finite number; expected {}", x, range.describe()));
  if (std::abs(x) > kMaxMagnitude)
    fail_at(node_line(node), key,
            fmt::format("{} is too large (magnitude above {}); expected {}", x, kMaxMagnitude,
                        range.describe()));
  if (!range.contains(x))
    fail_at(node_line(node), key,
            fmt::format("{} is out of range; expected {}", x, range.describe()));
  return x;
}

long TableReader::to_integer(std::string_view key, const toml::node& node, long lo, long hi) const {
  const auto* i = node.as_integer();
  if (!i) fail_at(node_line(node), key, "expected an integer, got " + describe_type(node));
  const auto x = i->get();
  if (x < lo || x > hi)
    fail_at(node_line(node), key,
            fmt::format("{} is out of range; expected {} <= value <= {}", x, lo, hi));
  return static_cast<long>(x);
}

double TableReader::number(std::string_view key, double fallback, const Range& range) {
  const toml::node* n = get(key);
  return n ? to_number(key, *n, range) : fallback;
}

double TableReader::required_number(std::string_view key, const Range& range) {
  const toml::node* n = get(key);
  if (!n) fail(key, fmt::format("is required (a number, {})", range.describe()));
  return to_number(key, *n, range);
}

std::optional<double> TableReader::optional_number(std::string_view key, const Range& range) {
  const toml::node* n = get(key);
  if (!n) return std::nullopt;
  return to_number(key, *n, range);
}

long TableReader::integer(std::string_view key, long fallback, long lo, long hi) {
  const toml::node* n = get(key);
  return n ? to_integer(key, *n, lo, hi) : fallback;
}

bool TableReader::boolean(std::string_view key, bool fallback) {
  return optional_boolean(key).value_or(fallback);
}

std::optional<bool> TableReader::optional_boolean(std::string_view key) {
  const toml::node* n = get(key);
  if (!n) return std::nullopt;
  const auto* b = n->as_boolean();
  if (!b) fail(key, "expected true or false, got " + describe_type(*n));
  return b->get();
}

std::optional<std::string> TableReader::optional_string(std::string_view key) {
  const toml::node* n = get(key);
  if (!n) return std::nullopt;
  const auto* s = n->as_string();
  if (!s) fail(key, "expected a string, got " + describe_type(*n));
  return s->get();
}

std::string TableReader::string(std::string_view key, const std::string& fallback) {
  return optional_string(key).value_or(fallback);
}

std::string TableReader::required_string(std::string_view key) {
  auto s = optional_string(key);
  if (!s) fail(key, "is required (a string)");
  if (s->empty()) fail(key, "must not be empty");
  return *s;
}

std::string TableReader::choice(std::string_view key, const std::string& fallback,
                                std::initializer_list<std::string_view> options) {
  const std::string s = string(key, fallback);
  for (auto o : options)
    if (s == o) return s;
  std::string list;
  for (auto o : options) list += (list.empty() ? "\"" : ", \"") + std::string(o) + "\"";
  fail(key, fmt::format("\"{}\" is not accepted; expected one of {}", s, list));
}

Vec3d TableReader::vector(std::string_view key, int dim, const Vec3d& fallback) {
  const toml::node* n = get(key);
  if (!n) return fallback;
  const auto* arr = n->as_array();
  if (!arr || static_cast<int>(arr->size()) != dim)
    fail(key, fmt::format("expected a vector of {} numbers (dimension = {}), got {}", dim, dim,
                          arr ? fmt::format("{} elements", arr->size()) : describe_type(*n)));
  Vec3d v{};
  for (int d = 0; d < dim; ++d) v[d] = to_number(key, *arr->get(d), Range::any("each element"));
  return v;
}

Vec3d TableReader::required_vector(std::string_view key, int dim) {
  if (!has(key)) fail(key, fmt::format("is required (a vector of {} numbers)", dim));
  return vector(key, dim, Vec3d{});
}

std::vector<Vec3d> TableReader::vector_list(std::string_view key, int dim,
                                            std::vector<int>* lines) {
  std::vector<Vec3d> out;
  const toml::node* n = get(key);
  if (!n) return out;
  const auto* arr = n->as_array();
  if (!arr) fail(key, "expected an array of vectors, got " + describe_type(*n));
  for (const toml::node& e : *arr) {
    const auto* row = e.as_array();
    if (!row || static_cast<int>(row->size()) != dim)
      fail_at(node_line(e), key,
              fmt::format("each entry must be a vector of {} numbers (dimension = {}), got {}", dim,
                          dim, row ? fmt::format("{} elements", row->size()) : describe_type(e)));
    Vec3d v{};
    for (int d = 0; d < dim; ++d) v[d] = to_number(key, *row->get(d), Range::any("each element"));
    out.push_back(v);
    if (lines) lines->push_back(node_line(e) > 0 ? node_line(e) : line_of(key));
  }
  return out;
}

std::vector<double> TableReader::number_list(std::string_view key, const Range& range) {
  std::vector<double> out;
  const toml::node* n = get(key);
  if (!n) return out;
  const auto* arr = n->as_array();
  if (!arr) fail(key, "expected an array of numbers, got " + describe_type(*n));
  for (const toml::node& e : *arr) out.push_back(to_number(key, e, range));
  return out;
}

std::vector<long> TableReader::integer_list(std::string_view key, long lo, long hi) {
  std::vector<long> out;
  const toml::node* n = get(key);
  if (!n) return out;
  const auto* arr = n->as_array();
  if (!arr) fail(key, "expected an array of integers, got " + describe_type(*n));
  for (const toml::node& e : *arr) out.push_back(to_integer(key, e, lo, hi));
  return out;
}

std::vector<std::string> TableReader::string_list(std::string_view key) {
  std::vector<std::string> out;
  const toml::node* n = get(key);
  if (!n) return out;
  const auto* arr = n->as_array();
  if (!arr) fail(key, "expected an array of strings, got " + describe_type(*n));
  for (const toml::node& e : *arr) {
    const auto* s = e.as_string();
    if (!s) fail_at(node_line(e), key, "expected strings, got " + describe_type(e));
    out.push_back(s->get());
  }
  return out;
}

const toml::table* TableReader::table(std::string_view key) {
  const toml::node* n = get(key);
  if (!n) return nullptr;
  const auto* t = n->as_table();
  if (!t)
    fail(key, fmt::format("expected a table ([{}]), got {}", qualified(key), describe_type(*n)));
  return t;
}

std::vector<const toml::table*> TableReader::table_array(std::string_view key) {
  std::vector<const toml::table*> out;
  const toml::node* n = get(key);
  if (!n) return out;
  const auto* arr = n->as_array();
  if (!arr || !arr->is_array_of_tables())
    fail(key, fmt::format("expected an array of tables ([[{}]]), got {}", qualified(key),
                          describe_type(*n)));
  for (const toml::node& e : *arr) out.push_back(e.as_table());
  return out;
}

void TableReader::finish() const {
  for (auto&& [k, v] : m_table) {
    if (m_known.count(k.str())) continue;
    std::string accepted;
    for (const auto& a : m_known) accepted += (accepted.empty() ? "" : ", ") + a;
    const int kl = static_cast<int>(k.source().begin.line);
    const std::string& file = k.source().path   ? *k.source().path
                              : v.source().path ? *v.source().path
                                                : m_file;
    throw InputError(file, kl > 0 ? kl : node_line(v), qualified(k.str()),
                     fmt::format("unknown key in {}; accepted keys: {}",
                                 m_path.empty() ? "the top level" : "[" + m_path + "]", accepted));
  }
}

}  // namespace tdem::scenario
