#pragma once
// Built-in verification cases (docs/MODEL.md §7): each runs a small simulation with an exact or
// analytic answer and returns rows comparing the two. `tdem validate` prints them and the
// test suite asserts them, so both run the same code.
#include <functional>
#include <string>
#include <vector>

namespace tdem::validation {

/// One checked quantity of a case.
struct Row {
  std::string case_name;
  std::string quantity;  ///< what is compared, with its unit
  double expected = 0.0;
  double measured = 0.0;
  double rel_error = 0.0;  ///< |measured - expected| / |expected| (|measured| when expected = 0)
  double tolerance = 0.0;
  bool pass = false;
};

/// Two-sided check: pass when rel_error <= tolerance.
Row compare(const std::string& case_name, const std::string& quantity, double expected,
            double measured, double tolerance);
/// Upper bound: expected = 0, pass when |measured| <= bound (rel_error = |measured|).
Row at_most(const std::string& case_name, const std::string& quantity, double measured,
            double bound);
/// One-sided lower bound: pass when measured >= expected * (1 - tolerance).
Row at_least(const std::string& case_name, const std::string& quantity, double expected,
             double measured, double tolerance);
/// Sign check: pass when measured < 0 (expected is reported as 0).
Row negative(const std::string& case_name, const std::string& quantity, double measured);

struct Case {
  std::string name;
  std::string description;
  std::function<std::vector<Row>()> run;
};

/// Every case, in a fixed order.
const std::vector<Case>& all_cases();
/// The case of that name, or nullptr.
const Case* find_case(const std::string& name);

// Case groups (each in its own file).
void register_mechanics_cases(std::vector<Case>& cases);
void register_plastic_cases(std::vector<Case>& cases);
void register_thermal_cases(std::vector<Case>& cases);
void register_relaxation_cases(std::vector<Case>& cases);

}  // namespace tdem::validation
