#include "tdem/validation/validation.hpp"

#include <cmath>

namespace tdem::validation {

Row compare(const std::string& case_name, const std::string& quantity, double expected,
            double measured, double tolerance) {
  Row r{case_name, quantity, expected, measured, 0.0, tolerance, false};
  r.rel_error =
      expected != 0.0 ? std::abs(measured - expected) / std::abs(expected) : std::abs(measured);
  r.pass = std::isfinite(measured) && r.rel_error <= tolerance;
  return r;
}

Row at_most(const std::string& case_name, const std::string& quantity, double measured,
            double bound) {
  Row r{case_name, quantity, 0.0, measured, std::abs(measured), bound, false};
  r.pass = std::isfinite(measured) && std::abs(measured) <= bound;
  return r;
}

Row at_least(const std::string& case_name, const std::string& quantity, double expected,
             double measured, double tolerance) {
  Row r{case_name, quantity, expected, measured, 0.0, tolerance, false};
  r.rel_error = std::abs(measured - expected) / std::abs(expected);
  r.pass = std::isfinite(measured) && measured >= expected * (1.0 - tolerance);
  return r;
}

Row negative(const std::string& case_name, const std::string& quantity, double measured) {
  Row r{case_name, quantity, 0.0, measured, std::abs(measured), 0.0, false};
  r.pass = std::isfinite(measured) && measured < 0.0;
  return r;
}

const std::vector<Case>& all_cases() {
  static const std::vector<Case> cases = [] {
    std::vector<Case> c;
    register_mechanics_cases(c);
    register_plastic_cases(c);
    register_thermal_cases(c);
    register_relaxation_cases(c);
    return c;
  }();
  return cases;
}

const Case* find_case(const std::string& name) {
  for (const auto& c : all_cases())
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace tdem::validation
