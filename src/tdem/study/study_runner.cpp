#include "tdem/study/study_runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <numeric>
#include <thread>
#include <vector>

#include "tdem/core/error.hpp"
#include "tdem/io/run_directory.hpp"
#include "tdem/io/run_log.hpp"
#include "tdem/study/comparison.hpp"
#include "tdem/study/plots.hpp"
#include "tdem/study/scenario_run.hpp"

namespace tdem::study {

namespace fs = std::filesystem;

bool is_study_output_name(const std::string& f) {
  for (const char* name :
       {"comparison.json", "comparison.md", "study.toml", "study.log", "plots.log"})
    if (f == name) return true;
  return f.starts_with(".") && f.ends_with(".tmp");
}

namespace {

int severity(int code) {
  return code == kExitOk ? 0 : code == kExitInterrupted ? 1 : 2;
}

/// Prepares the study folder: refused when it is a file or, without force, not empty; with
/// force, the study's own outputs (and its figure) are removed.
fs::path prepare_folder(const std::string& out, bool force) {
  io::RunDirectory::check(out, force);  // same rules as a run folder
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out))
    throw InputError(out, 0, "--out", "cannot create the folder: " + ec.message());
  if (force) {
    io::remove_outputs(out, is_study_output_name);
    const fs::path figures = fs::path(out) / "figures";
    if (fs::is_directory(figures, ec)) {
      io::remove_outputs(figures, io::is_figure_name);
      fs::remove(figures, ec);
    }
  }
  return fs::path(out);
}

int worker_count(const StudyConfig& study, const StudyOptions& opt) {
  int n = opt.jobs > 0 ? opt.jobs : study.parallel;
  if (n <= 0) n = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::clamp(n, 1, static_cast<int>(study.variants.size()));
}

}  // namespace

int run_study(const StudyConfig& study, const StudyOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  io::RunLog log(&std::cout);
  const int workers = worker_count(study, opt);
  // everything that can be checked is checked before the first system starts
  for (const VariantConfig& v : study.variants) {
    io::RunDirectory::check((fs::path(opt.out) / v.name).string(), opt.force);
    check_scenario(v.scenario);
  }
  const fs::path dir = prepare_folder(opt.out, opt.force);
  io::write_file_atomically(dir / "study.toml", study.text);
  log.line(fmt::format("tdem {}: study {} ({}), {} systems, {} at a time, into {}", TDEM_VERSION,
                       study.name, study.file, study.variants.size(), workers, dir.string()));
  for (const VariantConfig& v : study.variants)
    log.line(fmt::format("  {}: {} ({} particles{})", v.name, v.label, v.scenario.particles.size(),
                         v.role.empty() ? "" : ", plays system " + v.role));

  // the costliest first, so that the others fill the remaining workers
  std::vector<std::size_t> order(study.variants.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> cost;
  for (const VariantConfig& v : study.variants) cost.push_back(estimated_cost(v.scenario));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });

  std::vector<SystemRun> runs(study.variants.size());
  std::vector<std::exception_ptr> errors(study.variants.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  const bool parallel = workers > 1;
  auto work = [&] {
    while (true) {
      const std::size_t slot = next.fetch_add(1);
      if (slot >= order.size() || failed) return;
      const std::size_t k = order[slot];
      const VariantConfig& v = study.variants[k];
      const std::string prefix = parallel ? fmt::format("[{}] ", v.name) : "";
      runs[k].variant = &v;
      runs[k].run_dir = v.name;
      if (opt.stop && opt.stop()) {  // interrupted before this system began
        runs[k].summary.status = "not_run";
        runs[k].exit_code = kExitInterrupted;
        continue;
      }
      try {
        RunOptions ro;
        ro.out = (dir / v.name).string();
        ro.force = opt.force;
        ro.label = fmt::format("{} variant {}", study.file, v.name);
        ro.prefix = prefix;
        ro.plain_progress = parallel;
        ro.threads = parallel ? 1 : 0;
        ro.stop = opt.stop;
        ro.stop_reason = opt.stop_reason;
        RunResult r = run_scenario(v.scenario, ro);
        runs[k].exit_code = r.exit_code;
        runs[k].summary = std::move(r.summary);
        runs[k].wall_clock = r.wall_clock;
        if (opt.plots && r.exit_code == kExitOk)
          io::locked_write(
              std::cout,
              prefix + make_run_figures(r.dir, temperature_map_snapshots(runs[k].summary)).message +
                  "\n");
      } catch (...) {
        errors[k] = std::current_exception();
        failed = true;
      }
    }
  };
  {
    std::vector<std::thread> pool;
    for (int w = 1; w < workers; ++w) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);

  int code = kExitOk;
  for (const SystemRun& r : runs)
    if (severity(r.exit_code) > severity(code)) code = r.exit_code;
  Comparison cmp = compare(study, runs);
  cmp.parallel = workers;
  cmp.wall_clock = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  io::write_file_atomically(dir / "comparison.json", comparison_json(cmp));
  io::write_file_atomically(dir / "comparison.md", comparison_markdown(cmp));

  log.line(fmt::format("study {}: {} systems in {}", code == kExitOk ? "completed" : "stopped",
                       runs.size(), io::format_duration(cmp.wall_clock)));
  for (const SystemMetrics& s : cmp.systems)
    log.line(fmt::format(
        "  {}: {}, solid fraction {:.4f}, coordination {:.3f}, heat {:.4g} J, mean rise {:.4g} "
        "K, peak {:.6g} K, D_e {:.3g} m^2/s, t_half (geometric mean) {:.3g} s, {:.1f} s",
        s.name, s.status, s.solid_fraction, s.coordination, s.heat_generated, s.mean_rise,
        s.peak_temperature, s.diffusivity, s.t_half_geomean, s.wall_clock));
  const Findings& f = cmp.findings;
  auto said = [](const std::optional<bool>& b) {
    return b ? (*b ? std::string("true") : std::string("false")) : std::string("n/a");
  };
  log.line(
      fmt::format("  findings: log law min R^2 {:.4f} ({} of {} probes >= {}), "
                  "A_hotter_than_B {}, C_faster_than_A {} (t_half ratio {:.3g}), "
                  "C_higher_diffusivity_than_A {}",
                  f.log_law_min_R2, f.log_law_probes_holding, f.log_law_probes, kLogLawR2,
                  said(f.A_hotter_than_B), said(f.C_faster_than_A), f.t_half_ratio_C_A,
                  said(f.C_higher_diffusivity_than_A)));
  log.line(fmt::format("  comparison: {} and {}", (dir / "comparison.md").string(),
                       (dir / "comparison.json").string()));
  if (opt.plots) log.line(make_study_figures(dir).message);
  io::write_file_atomically(dir / "study.log", log.text());
  return code;
}

}  // namespace tdem::study
