// `tdem validate`: runs the built-in verification cases and prints a table or JSON.
#include <chrono>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "tdem/core/error.hpp"
#include "tdem/validation/validation.hpp"

namespace tdem::app {
namespace {

struct ValidateOptions {
  bool json = false;
  std::vector<std::string> cases;
  bool list = false;
};

int run_validate(const ValidateOptions& opt) {
  using validation::all_cases;
  if (opt.list) {
    for (const auto& c : all_cases()) std::printf("%-26s %s\n", c.name.c_str(), c.description.c_str());
    return kExitOk;
  }
  std::vector<const validation::Case*> selected;
  if (opt.cases.empty()) {
    for (const auto& c : all_cases()) selected.push_back(&c);
  } else {
    for (const auto& name : opt.cases) {
      const auto* c = validation::find_case(name);
      if (!c) throw InputError("", 0, "--case", "unknown case '" + name + "' (see tdem validate --list)");
      selected.push_back(c);
    }
  }
  std::vector<validation::Row> rows;
  if (!opt.json)
    std::printf("%-26s %-58s %13s %13s %10s %9s %s\n", "case", "quantity", "expected", "measured",
                "rel_error", "tolerance", "pass");
  for (const auto* c : selected) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto case_rows = c->run();
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (const auto& r : case_rows) {
      rows.push_back(r);
      if (!opt.json)
        std::printf("%-26s %-58s %13.6g %13.6g %10.3g %9.3g %s\n", r.case_name.c_str(),
                    r.quantity.c_str(), r.expected, r.measured, r.rel_error, r.tolerance,
                    r.pass ? "yes" : "NO");
    }
    if (!opt.json) std::fprintf(stderr, "  (%s: %.1f s)\n", c->name.c_str(), secs);
  }
  bool all_pass = !rows.empty();
  for (const auto& r : rows) all_pass = all_pass && r.pass;
  if (opt.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& r : rows)
      out.push_back({{"case", r.case_name}, {"quantity", r.quantity}, {"expected", r.expected},
                     {"measured", r.measured}, {"rel_error", r.rel_error},
                     {"tolerance", r.tolerance}, {"pass", r.pass}});
    std::cout << out.dump(2) << "\n";
  } else {
    int passed = 0;
    for (const auto& r : rows) passed += r.pass ? 1 : 0;
    std::printf("%d passed, %d failed\n", passed, static_cast<int>(rows.size()) - passed);
  }
  return all_pass ? kExitOk : kExitFailure;
}

}  // namespace

void add_validate_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand("validate", "Run the built-in verification cases");
  cmd->add_flag("--json", opt->json, "Print the results as a JSON array");
  cmd->add_option("--case", opt->cases, "Run only these cases (repeatable)");
  cmd->add_flag("--list", opt->list, "List the cases and exit");
  cmd->callback([opt, &exit_code] { exit_code = run_validate(*opt); });
}

}  // namespace tdem::app
