cmake_minimum_required(VERSION 3.25)
project(thermodem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# The build runs where it is built (make run / make test): tuned for this CPU by default
# (the vectorised pair kernel gains ~1.45x with AVX-512 over SSE2, docs/BENCHMARKS.md).
# OFF: a portable x86-64 binary, to copy to other machines.
option(TDEM_NATIVE "Tune for the build machine (-march=native)" ON)
option(TDEM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(TDEM_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(TDEM_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(TDEM_FUZZ "Build the libFuzzer target of the scenario loader (clang; scripts/fuzz.sh)" OFF)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(fmt CONFIG REQUIRED)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(Eigen3 CONFIG REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_library(tdem_options INTERFACE)
# -fno-math-errno and -fno-trapping-math let GCC vectorise the pair kernel (sqrt without errno,
# if-conversion of the Coulomb selections); tdem reads no errno and no FP exception flags.
target_compile_options(tdem_options INTERFACE -Wall -Wextra -Wpedantic -fno-math-errno
                                              -fno-trapping-math)
if(TDEM_NATIVE)
  target_compile_options(tdem_options INTERFACE -march=native)
endif()
if(TDEM_SANITIZE)
  # -fno-sanitize-recover: a UBSan finding aborts the test like an ASan one
  target_compile_options(tdem_options INTERFACE -fsanitize=address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(tdem_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
set(TDEM_TOML_TARGET tomlplusplus::tomlplusplus)
if(TDEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TDEM_FUZZ needs clang++ (scripts/fuzz.sh configures build/fuzz with it)")
  endif()
  target_compile_options(tdem_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(tdem_options INTERFACE -fsanitize=address,undefined)
  # toml++ compiled into the library (header-only) so that the fuzzer instruments the parser
  get_target_property(TDEM_TOML_INCLUDE tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
  add_library(tdem_toml_header_only INTERFACE)
  target_include_directories(tdem_toml_header_only INTERFACE ${TDEM_TOML_INCLUDE})
  target_compile_definitions(tdem_toml_header_only INTERFACE TOML_HEADER_ONLY=1)
  set(TDEM_TOML_TARGET tdem_toml_header_only)
endif()

file(GLOB_RECURSE TDEM_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/tdem/*.cpp)
add_library(tdem_lib STATIC ${TDEM_SOURCES})
add_library(tdem::lib ALIAS tdem_lib)
target_include_directories(tdem_lib PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tdem_lib
  PUBLIC tdem_options fmt::fmt nlohmann_json::nlohmann_json Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE ${TDEM_TOML_TARGET})
target_compile_definitions(tdem_lib PUBLIC TDEM_VERSION="${PROJECT_VERSION}")

file(GLOB TDEM_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/tdem/*.cpp)
add_executable(tdem ${TDEM_APP_SOURCES})
target_link_libraries(tdem PRIVATE tdem_lib CLI11::CLI11)
set_target_properties(tdem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(TDEM_FUZZ)
  add_executable(fuzz_scenario tests/fuzz/fuzz_scenario.cpp)
  target_link_libraries(fuzz_scenario PRIVATE tdem_lib)
  target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_scenario PRIVATE TDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(fuzz_scenario PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
if(TDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TDEM_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
