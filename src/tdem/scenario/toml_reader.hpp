#pragma once
// TableReader: typed, range-checked access to one TOML table that remembers which keys it
// was asked about and rejects the rest. Every mistake becomes an InputError with file:line
// and the dotted key. Internal to the scenario loader (includes toml++).
#include <toml++/toml.h>

#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "tdem/scenario/scenario.hpp"

namespace tdem::scenario {

/// An accepted interval of a number, and how the message writes it ("0 < e <= 1").
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_inclusive = false, hi_inclusive = false;
  std::string symbol = "x";

  static Range positive(std::string sym) { return {0.0, kInf, false, false, std::move(sym)}; }
  static Range non_negative(std::string sym) { return {0.0, kInf, true, false, std::move(sym)}; }
  /// lo < x < hi
  static Range open(double lo, double hi, std::string sym) {
    return {lo, hi, false, false, std::move(sym)};
  }
  /// lo < x <= hi
  static Range left_open(double lo, double hi, std::string sym) {
    return {lo, hi, false, true, std::move(sym)};
  }
  /// lo <= x <= hi
  static Range closed(double lo, double hi, std::string sym) {
    return {lo, hi, true, true, std::move(sym)};
  }
  static Range any(std::string sym) { return {-kInf, kInf, false, false, std::move(sym)}; }

  bool contains(double x) const;
  std::string describe() const;  ///< e.g. "-1 < nu < 0.5"

  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

/// Largest magnitude accepted for any number in a scenario (beyond it, arithmetic on the
/// value would overflow).
inline constexpr double kMaxMagnitude = 1e100;

class TableReader {
 public:
  /// table: the TOML table; file: for messages; path: dotted name of the table ("" = root).
  TableReader(const toml::table& table, std::string file, std::string path);

  int line() const;                         ///< line of the table's header (or first key)
  int line_of(std::string_view key) const;  ///< line of a key's value; the table's if absent
  bool has(std::string_view key);           ///< present? (marks the key as known)
  bool is_string(std::string_view key);     ///< present and a string? (marks it as known)
  std::string qualified(std::string_view key) const;  ///< "material.poisson_ratio"
  const std::string& file() const { return m_file; }
  /// The file a key's value comes from: its node's source, else the table's, else file().
  const std::string& file_of(std::string_view key) const;

  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  [[noreturn]] void fail_at(int line, std::string_view key, const std::string& message) const;

  double number(std::string_view key, double fallback, const Range& range);
  double required_number(std::string_view key, const Range& range);
  std::optional<double> optional_number(std::string_view key, const Range& range);
  long integer(std::string_view key, long fallback, long lo, long hi);
  bool boolean(std::string_view key, bool fallback);
  std::optional<bool> optional_boolean(std::string_view key);
  std::string string(std::string_view key, const std::string& fallback);
  std::optional<std::string> optional_string(std::string_view key);
  std::string required_string(std::string_view key);
  /// one of the given words; the message lists them
  std::string choice(std::string_view key, const std::string& fallback,
                     std::initializer_list<std::string_view> options);
  /// a vector of exactly dim numbers, padded with zeros to 3
  Vec3d vector(std::string_view key, int dim, const Vec3d& fallback);
  Vec3d required_vector(std::string_view key, int dim);
  /// an array of dim-vectors; lines (optional) receives the line of each
  std::vector<Vec3d> vector_list(std::string_view key, int dim, std::vector<int>* lines);
  std::vector<double> number_list(std::string_view key, const Range& range);
  std::vector<long> integer_list(std::string_view key, long lo, long hi);
  std::vector<std::string> string_list(std::string_view key);
  /// an optional sub-table ([thermal]); nullptr when absent
  const toml::table* table(std::string_view key);
  /// an array of tables ([[material]]); empty when absent
  std::vector<const toml::table*> table_array(std::string_view key);

  /// Rejects every key that no accessor asked about, naming the accepted ones.
  void finish() const;

 private:
  const toml::node* get(std::string_view key);
  double to_number(std::string_view key, const toml::node& node, const Range& range) const;
  long to_integer(std::string_view key, const toml::node& node, long lo, long hi) const;

  const toml::table& m_table;
  std::string m_file;
  std::string m_path;
  std::set<std::string, std::less<>> m_known;
};

/// "a string", "an array", ... for messages.
std::string describe_type(const toml::node& node);
/// line of a node's source, 0 when unknown
int node_line(const toml::node& node);

}  // namespace tdem::scenario
