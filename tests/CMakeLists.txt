find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE TDEM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# tests/fuzz is the libFuzzer target (TDEM_FUZZ=ON, scripts/fuzz.sh), not part of the suite
list(FILTER TDEM_TEST_SOURCES EXCLUDE REGEX "/tests/fuzz/")
add_executable(tdem_tests ${TDEM_TEST_SOURCES})
target_link_libraries(tdem_tests PRIVATE tdem_lib GTest::gtest_main)
target_compile_definitions(tdem_tests PRIVATE
  TDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TDEM_BINARY="$<TARGET_FILE:tdem>")
add_dependencies(tdem_tests tdem)
# Tests run two at a time (ctest -j2 on two cores): one OpenMP thread each, so no test
# waits at a barrier for a thread that lost its core. Threading tests set their own count.
gtest_discover_tests(tdem_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_NUM_THREADS=1")
