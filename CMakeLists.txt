cmake_minimum_required(VERSION 3.25)
project(polywall VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(POLYWALL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POLYWALL_BUILD_TESTS "Build the tests" ON)
option(POLYWALL_BUILD_BENCH "Build the benchmarks" ON)
# The Python module stays out of the sanitizer build: /usr/bin/python3 would have to preload the sanitizer
# runtime, and the module runs the same sim/ code the sanitized tests already cover.
include(CMakeDependentOption)
cmake_dependent_option(POLYWALL_BUILD_PYTHON "Build the polywall Python module" ON "NOT POLYWALL_SANITIZE"
                       OFF)
# libFuzzer targets (tests/fuzz) with ASan and UBSan; needs clang: CC=clang CXX=clang++, its own build folder.
# With POLYWALL_SANITIZE and the tests too, one clang build serves both `make fuzz` and `make test-sanitize`.
option(POLYWALL_FUZZ "Build the libFuzzer targets (clang only)" OFF)

# Warnings stay on for every polywall target (STYLE.md, Build).
add_library(polywall_warnings INTERFACE)
target_compile_options(polywall_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(POLYWALL_SANITIZE)
  target_compile_options(polywall_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                     -fno-sanitize-recover=undefined)
  target_link_options(polywall_warnings INTERFACE -fsanitize=address,undefined)
endif()

if(POLYWALL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "POLYWALL_FUZZ needs clang (configure with CC=clang CXX=clang++)")
  endif()
  # Coverage instrumentation and the sanitizers on every file, so the fuzzer is guided by polywall's code.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)

add_subdirectory(scenario)
add_subdirectory(sim)
add_subdirectory(store)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
add_subdirectory(sweep)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/report/CMakeLists.txt)
  add_subdirectory(report)
endif()
add_subdirectory(app)
if(POLYWALL_BUILD_PYTHON)
  add_subdirectory(python)
endif()
# The build tree's share/polywall, the install rules, the man page and the .deb.
add_subdirectory(packaging)

if(POLYWALL_BUILD_TESTS)
  # The tests stay one file per object in a unity build: their files share helper names (error_of,
  # read_file, kTol) that in one batch would clash or, worse, overload each other.
  set(CMAKE_UNITY_BUILD OFF)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
elseif(POLYWALL_FUZZ)
  set(CMAKE_UNITY_BUILD OFF)
  add_subdirectory(tests/fuzz)  # the fuzzers alone
endif()
if(POLYWALL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Unity builds (-DCMAKE_UNITY_BUILD=ON: CI and the sanitizer build, Makefile) compile a folder's files in
# batches, one translation unit each. Files whose file-local names (anonymous namespace) clash with a
# batch-mate's stay out of the batches, and so do targets where most files clash (and the tests, above).
set_source_files_properties(store/run_files.cpp TARGET_DIRECTORY polywall_store
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
set_source_files_properties(report/plot_heatmap.cpp TARGET_DIRECTORY polywall_report
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
set_target_properties(polywall polywall_draw polywall_app_common PROPERTIES UNITY_BUILD OFF)
if(TARGET polywall_bench)
  set_target_properties(polywall_bench PROPERTIES UNITY_BUILD OFF)
endif()
