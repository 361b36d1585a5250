// Every built-in verification case is also a test: each row must pass.
#include <gtest/gtest.h>

#include "tdem/validation/validation.hpp"

namespace {

class ValidationCase : public ::testing::TestWithParam<std::string> {};

TEST_P(ValidationCase, AllRowsPass) {
  const auto* c = tdem::validation::find_case(GetParam());
  ASSERT_NE(c, nullptr);
  const auto rows = c->run();
  ASSERT_FALSE(rows.empty());
  for (const auto& r : rows) {
    EXPECT_TRUE(r.pass) << r.quantity << ": expected " << r.expected << ", measured "
                        << r.measured << " (rel. error " << r.rel_error << ", tolerance "
                        << r.tolerance << ")";
  }
}

std::vector<std::string> case_names() {
  std::vector<std::string> names;
  for (const auto& c : tdem::validation::all_cases()) names.push_back(c.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Verification, ValidationCase, ::testing::ValuesIn(case_names()),
                         [](const auto& info) { return info.param; });

}  // namespace
