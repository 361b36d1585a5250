# Benchmarks: never part of the test run. Results and how to run them: docs/BENCHMARKS.md.
find_package(benchmark CONFIG REQUIRED)

# whole-run benchmark: relaxation of a 100,000-particle 2D compact
add_executable(bench_relax_2d bench_relax_2d.cpp)
target_link_libraries(bench_relax_2d PRIVATE tdem_lib)

# micro benchmark: the Hertz-Mindlin contact kernel, ns per contact
add_executable(bench_contact_kernel bench_contact_kernel.cpp)
target_link_libraries(bench_contact_kernel PRIVATE tdem_lib benchmark::benchmark)

# coupled stepping of a dense 100,000-disk 2D compact: particle-steps/s, ns per contact
add_executable(bench_compact_2d bench_compact_2d.cpp)
target_link_libraries(bench_compact_2d PRIVATE tdem_lib)

# time per particle-step and bytes per particle from 1e3 to 1e6 spheres (CSV;
# bench/run_scaling.sh runs it and plots docs/figures/scaling_n.png)
add_executable(bench_scaling_3d bench_scaling_3d.cpp)
target_link_libraries(bench_scaling_3d PRIVATE tdem_lib)

# micro benchmark: the whole pair loop (Simulation::step) over a real neighbour list
add_executable(bench_pair_loop bench_pair_loop.cpp)
target_link_libraries(bench_pair_loop PRIVATE tdem_lib benchmark::benchmark)

# the host, not the engine: how far a records-like particle pass scales from 1 to 2 threads
add_executable(bench_stream_pass bench_stream_pass.cpp)
target_link_libraries(bench_stream_pass PRIVATE benchmark::benchmark OpenMP::OpenMP_CXX)

# micro benchmark: the snapshot writers (CSV, VTU), ns per particle and MB/s of text
add_executable(bench_snapshot_io bench_snapshot_io.cpp)
target_link_libraries(bench_snapshot_io PRIVATE tdem_lib benchmark::benchmark)

set_target_properties(bench_relax_2d bench_contact_kernel bench_compact_2d bench_scaling_3d
  bench_pair_loop bench_stream_pass bench_snapshot_io PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
