// Scaling in N of the coupled step (mechanics + conduction) on the dense 3D FCC box of
// bench/bench_scenes.hpp (the reference case bench/dense_fcc_thermal.toml at any size),
// one thread by default. Prints one CSV row per (order, N): time per particle-step, ns per
// contact and peak memory per particle. Each size runs in its own child process, so its
// peak RSS (getrusage ru_maxrss) is its own.
//
//   bench_scaling_3d [--sizes 1000,3000,...] [--order lattice|shuffled|morton|cells|all|a,b]
//                    [--blocks B] [--work W] [--threads T] [--rounds R]
//
// Defaults: sizes 1e3, 3e3, 1e4, 3e4, 1e5, 3e5, 1e6 (N = m^3 with m = round(cbrt(size))),
// order lattice, 10 timed blocks after one warm-up block, W = 1.5e6 particle-steps per block
// (at least 2 steps), 1 thread. The reported wall time is the fastest block (the machine may
// be shared: the minimum is the least disturbed measurement), the median beside it, and the
// process CPU time of the fastest block (cpu_*: excludes waits for a core; with one thread it
// equals the wall time on an idle machine). With --rounds R the whole sweep runs R times
// and each (order, N) keeps the row of its fastest round: on a host whose speed changes
// from minute to minute, the rounds put minutes between the repeats of one size.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench_scenes.hpp"

namespace {

using namespace tdem;
using namespace tdem::bench;

struct Options {
  std::vector<long> sizes{1000, 3000, 10000, 30000, 100000, 300000, 1000000};
  std::vector<Order> orders{Order::lattice};
  int blocks = 10;
  double work = 1.5e6;  // particle-steps per timed block
  int threads = 1;
  int rounds = 1;
};

std::vector<long> parse_sizes(const char* s) {
  std::vector<long> out;
  for (const char* p = s; *p;) {
    char* end = nullptr;
    out.push_back(std::lround(std::strtod(p, &end)));
    p = *end == ',' ? end + 1 : end;
    if (end == p && *p) break;
  }
  return out;
}

void run_one(const Options& opt, Order order, long size, FILE* out) {
  const int m = std::max(2, static_cast<int>(std::lround(std::cbrt(static_cast<double>(size)))));
  const double rss_before = current_rss_bytes();
  const auto t0 = std::chrono::steady_clock::now();
  Simulation<3> sim;
  build_fcc_box(sim, m, order, opt.threads);
  const double setup_s = seconds_since(t0);
  const auto n = static_cast<long>(sim.particles.size());
  const long steps = std::max(2L, std::lround(opt.work / static_cast<double>(n)));
  sim.run(steps);  // warm-up: first touch of every buffer, caches, branch predictors
  const long builds0 = sim.neighbor_list().builds();
  std::vector<double> block_s, block_cpu;
  long contacts = 0, wall_contacts = 0;
  for (int b = 0; b < opt.blocks; ++b) {
    const auto tb = std::chrono::steady_clock::now();
    const double cb = cpu_seconds();
    sim.run(steps);
    block_s.push_back(seconds_since(tb));
    block_cpu.push_back(cpu_seconds() - cb);
    contacts += sim.stats().particle_contacts;
    wall_contacts += sim.stats().wall_contacts;
  }
  const long builds = sim.neighbor_list().builds() - builds0;
  contacts /= opt.blocks;
  wall_contacts /= opt.blocks;
  std::vector<double> sorted = block_s;
  std::sort(sorted.begin(), sorted.end());
  const double best = sorted.front(), median = sorted[sorted.size() / 2];
  const double per_step = best / static_cast<double>(steps);
  const double cpu_per_step =
      *std::min_element(block_cpu.begin(), block_cpu.end()) / static_cast<double>(steps);
  const double peak = peak_rss_bytes();
  const double nd = static_cast<double>(n), cd = static_cast<double>(contacts + wall_contacts);
  std::fprintf(out,
               "%s,%d,%ld,%ld,%ld,%zu,%ld,%d,%.4f,%.4f,%.2f,%.2f,%.2f,%.2f,%.2f,%.4g,%ld,%.0f,%.1f,"
               "%.1f,%d\n",
               order_name(order), opt.threads, n, contacts, wall_contacts,
               sim.neighbor_list().pairs(), steps, opt.blocks, setup_s, best, 1e9 * per_step / nd,
               1e9 * median / static_cast<double>(steps) / nd, 1e9 * cpu_per_step / nd,
               1e9 * per_step / cd, 1e9 * cpu_per_step / cd, static_cast<double>(n) / per_step,
               builds, peak, peak / static_cast<double>(n),
               (peak - rss_before) / static_cast<double>(n), opt.rounds);
  std::fflush(out);
}

/// Runs one size in a child process (its own peak RSS); its CSV row, or "" on failure.
std::string run_child(const Options& opt, Order order, long size) {
  int fds[2];
  if (pipe(fds) != 0) {
    std::perror("pipe");
    return {};
  }
  const pid_t pid = fork();
  if (pid < 0) {
    std::perror("fork");
    return {};
  }
  if (pid == 0) {
    close(fds[0]);
    FILE* out = fdopen(fds[1], "w");
    run_one(opt, order, size, out);
    std::fclose(out);
    _exit(0);
  }
  close(fds[1]);
  std::string row;
  char buf[512];
  ssize_t got = 0;
  while ((got = read(fds[0], buf, sizeof buf)) > 0) row.append(buf, static_cast<std::size_t>(got));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || row.empty()) return {};
  return row;
}

/// The row's ns_per_particle_step (its 11th field).
double ns_per_particle_step(const std::string& row) {
  std::size_t at = 0;
  for (int field = 0; field < 10; ++field) at = row.find(',', at) + 1;
  return std::atof(row.c_str() + at);
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string key = argv[a], value = argv[a + 1];
    if (key == "--sizes") {
      opt.sizes = parse_sizes(value.c_str());
    } else if (key == "--order") {  // one order, a comma-separated list, or all
      opt.orders.clear();
      for (std::size_t at = 0; at <= value.size();) {
        const std::size_t comma = std::min(value.find(',', at), value.size());
        const std::string name = value.substr(at, comma - at);
        at = comma + 1;
        if (name == "all") {
          opt.orders = {Order::lattice, Order::shuffled, Order::morton, Order::cells};
        } else if (name == "lattice" || name == "shuffled" || name == "morton" || name == "cells") {
          opt.orders.push_back(name == "lattice"    ? Order::lattice
                               : name == "shuffled" ? Order::shuffled
                               : name == "morton"   ? Order::morton
                                                    : Order::cells);
        } else {
          std::fprintf(stderr, "--order %s: lattice, shuffled, morton, cells or all\n",
                       name.c_str());
          return 2;
        }
      }
    } else if (key == "--blocks") {
      opt.blocks = std::max(1, std::atoi(value.c_str()));
    } else if (key == "--work") {
      opt.work = std::atof(value.c_str());
    } else if (key == "--threads") {
      opt.threads = std::max(1, std::atoi(value.c_str()));
    } else if (key == "--rounds") {
      opt.rounds = std::max(1, std::atoi(value.c_str()));
    } else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      return 2;
    }
  }
  std::printf(
      "order,threads,n,contacts,wall_contacts,listed_pairs,steps_per_block,blocks,setup_s,"
      "best_block_s,ns_per_particle_step,ns_per_particle_step_median,cpu_ns_per_particle_step,"
      "ns_per_contact,cpu_ns_per_contact,"
      "particle_steps_per_s,list_builds,peak_rss_bytes,bytes_per_particle,"
      "net_bytes_per_particle,rounds\n");
  std::fflush(stdout);
  // per (order, size): the row of the fastest round
  std::vector<std::string> best(opt.orders.size() * opt.sizes.size());
  for (int round = 0; round < opt.rounds; ++round)
    for (std::size_t o = 0; o < opt.orders.size(); ++o)
      for (std::size_t k = 0; k < opt.sizes.size(); ++k) {
        const std::string row = run_child(opt, opt.orders[o], opt.sizes[k]);
        if (row.empty()) {
          std::fprintf(stderr, "size %ld (%s) failed\n", opt.sizes[k], order_name(opt.orders[o]));
          return 1;
        }
        std::string& b = best[o * opt.sizes.size() + k];
        if (b.empty() || ns_per_particle_step(row) < ns_per_particle_step(b)) b = row;
        if (opt.rounds > 1)
          std::fprintf(stderr, "round %d/%d: %s", round + 1, opt.rounds, row.c_str());
      }
  for (const std::string& row : best) std::fputs(row.c_str(), stdout);
  return 0;
}
