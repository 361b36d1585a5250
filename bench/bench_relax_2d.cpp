// Whole-run benchmark of the relaxation stage (MODEL.md §5.3): a 2D compact of ~100,000
// polydisperse iron disks (a jittered triangular lattice, contacts from the engine's own
// contact law), a hot disk in the middle, relaxed over 1e4 s of physical time with the
// implicit solver; probes sampled on a log time grid.
//
//   bench_relax_2d [--threads N] [--scheme be|bdf2] [--growth G] [--tolerance TOL]
//                  [--solver jacobi|eigen]
//
// Defaults: BDF2 with 10% step growth (the accurate setting of the relaxation_explicit_vs_
// implicit case; `--scheme be --growth 1.05` gives the solver's own defaults), CG tolerance
// 1e-10, matrix-free Jacobi CG, all cores (--threads 0). Run it on an otherwise idle
// machine: OpenMP threads that share cores with other busy processes stall.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "tdem/sim/probe.hpp"
#include "tdem/thermal/implicit_relaxation.hpp"
#include "tdem/thermal/lattice_packing.hpp"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

tdem::Material iron() {
  tdem::Material m;
  m.name = "iron";
  m.density = 7800.0;
  m.youngs_modulus = 2e11;
  m.poisson_ratio = 0.29;
  m.conductivity = 80.0;
  m.specific_heat = 450.0;
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tdem;
  ImplicitOptions opt;
  opt.threads = 0;
  opt.scheme = ImplicitScheme::bdf2;
  opt.growth = 1.1;
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string key = argv[a], value = argv[a + 1];
    if (key == "--threads")
      opt.threads = std::atoi(value.c_str());
    else if (key == "--scheme")
      opt.scheme = value == "be" ? ImplicitScheme::backward_euler : ImplicitScheme::bdf2;
    else if (key == "--growth")
      opt.growth = std::atof(value.c_str());
    else if (key == "--tolerance")
      opt.cg_tolerance = std::atof(value.c_str());
    else if (key == "--solver")
      opt.linear_solver = value == "eigen" ? LinearSolver::eigen_cg : LinearSolver::jacobi_cg;
    else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      return 2;
    }
  }
  constexpr int kColumns = 320, kRows = 313;  // 100,160 disks
  constexpr double kSpacing = 1e-3;           // l [m]
  constexpr double kEnd = 1e4;                // physical time [s]

  const auto t_start = std::chrono::steady_clock::now();
  Simulation<2> sim;
  TriangularLattice lat;
  lat.spacing = kSpacing;
  lat.radius = 0.51 * kSpacing;  // mean overlap 2% of l
  lat.radius_spread = 0.04;
  lat.jitter = 0.02;
  lat.seed = 2024;
  lat.material = sim.materials.add(iron());
  sim.materials.finalize(DampingModel::calibrated);
  sim.params.dt = 1.0;
  add_lattice_strip(sim, lat, kColumns, kRows);
  const Vec2 mid{{0.5 * kColumns * kSpacing, 0.5 * (kRows - 1) * kSpacing * std::sqrt(3.0) / 2}};
  for (std::size_t i = 0; i < sim.particles.size(); ++i)
    if (norm(sim.particles.x[i] - mid) < 20.0 * kSpacing) sim.particles.temperature[i] = 400.0;
  sim.setup();
  ConductanceGraph graph = sim.conductance_graph();
  const double t_setup = seconds_since(t_start);

  ProbeSet probes;
  for (const double d : {0.0, 25.0, 50.0, 100.0, 150.0}) {
    const Vec2 c = mid + Vec2{{d * kSpacing, 0.0}};
    const Vec2 b{{2.0 * kSpacing, 2.0 * kSpacing}};
    probes.add(Probe::in_box("x+" + std::to_string(static_cast<int>(d)) + "l", sim.particles, c - b,
                             c + b));
  }
  const double limit = graph.explicit_step_limit();
  std::vector<double> t = sim.particles.temperature;
  const double e0 = graph.heat_content(t);
  const auto t_solve = std::chrono::steady_clock::now();
  ImplicitRelaxation solver(std::move(graph), opt);
  std::vector<double> times = log_time_grid(0.1, kEnd, 5.0);
  times.insert(times.begin(), 0.0);
  advance_through(solver, t, times,
                  [&](double time, const std::vector<double>& temp) { probes.sample(time, temp); });
  const double wall = seconds_since(t_solve);
  const double drift = solver.graph().heat_content(t) / e0 - 1.0;

  const auto& st = solver.stats();
  std::printf("bench_relax_2d: %zu particles, %zu contacts, explicit limit %.4g s\n",
              solver.graph().nodes(), solver.graph().edges(), limit);
  std::printf("scheme %s, growth %.3g, CG tolerance %.1e, %s, threads %d\n",
              opt.scheme == ImplicitScheme::bdf2 ? "bdf2" : "backward_euler", opt.growth,
              opt.cg_tolerance, opt.linear_solver == LinearSolver::eigen_cg ? "eigen" : "jacobi",
              opt.threads > 0 ? opt.threads : omp_get_max_threads());
  std::printf("setup (packing, contacts, graph) %.2f s\n", t_setup);
  std::printf(
      "relaxation to %.0f s: wall %.2f s, %ld steps, %ld CG iterations (max %d per "
      "step), largest step %.4g s\n",
      kEnd, wall, st.steps, st.cg_iterations, st.max_cg_iterations, st.largest_step);
  std::printf("explicit steps for the same run: %.3g (%.0fx more)\n", kEnd / (0.9 * limit),
              kEnd / (0.9 * limit) / static_cast<double>(st.steps));
  std::printf("relative change of sum m c T: %.2e\n", drift);
  std::printf("%10s", "t [s]");
  for (std::size_t k = 0; k < probes.size(); ++k)
    std::printf(" %10s", probes.probe(k).name().c_str());
  std::printf("\n");
  for (std::size_t s = 0; s < probes.times().size(); ++s) {
    std::printf("%10.4g", probes.times()[s]);
    for (std::size_t k = 0; k < probes.size(); ++k) std::printf(" %10.4f", probes.series(k)[s]);
    std::printf("\n");
  }
  return 0;
}
