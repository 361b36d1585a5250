# Benchmarks: never part of the test run. Results and how to run them: docs/BENCHMARKS.md.
find_package(benchmark CONFIG REQUIRED)

# whole-run benchmark: relaxation of a 100,000-particle 2D compact
add_executable(bench_relax_2d bench_relax_2d.cpp)
target_link_libraries(bench_relax_2d PRIVATE tdem_lib)

# micro benchmark: the Hertz-Mindlin contact kernel, ns per contact
add_executable(bench_contact_kernel bench_contact_kernel.cpp)
target_link_libraries(bench_contact_kernel PRIVATE tdem_lib benchmark::benchmark)

set_target_properties(bench_relax_2d bench_contact_kernel PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
