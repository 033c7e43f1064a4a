# Fuzz targets (libFuzzer) and their regression replay.
#
# Every target is one LLVMFuzzerTestOneInput over the code it names. In the ordinary build each becomes a
# replay program that CTest runs over its regression inputs and seed corpus (label fuzz), so `make test`
# and `make test-sanitize` keep every input the fuzzer ever found. With POLYWALL_FUZZ (clang: `make fuzz`,
# in the sanitizer build) each also becomes a libFuzzer binary, fuzz_<name>, with ASan and UBSan.
find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYWALL_FUZZ_PNG REQUIRED IMPORTED_TARGET libpng)

# The code under test is compiled into each target, not linked from its layer's library: the fuzz build
# then compiles a handful of files instead of the whole renderer.
set(fuzz_scenario_sources scenario_fuzz.cpp)
set(fuzz_scenario_libs polywall_sim)
set(fuzz_png_sources png_fuzz.cpp ${PROJECT_SOURCE_DIR}/render/png.cpp ${PROJECT_SOURCE_DIR}/store/output_file.cpp
                     ${PROJECT_SOURCE_DIR}/render/image_diff.cpp)
set(fuzz_png_libs polywall_sim PkgConfig::POLYWALL_FUZZ_PNG)
set(fuzz_npy_sources npy_fuzz.cpp)
set(fuzz_npy_libs polywall_store polywall_sim)

set(fuzz_sweep_sources sweep_fuzz.cpp ${PROJECT_SOURCE_DIR}/sweep/sweep_file.cpp ${PROJECT_SOURCE_DIR}/sweep/axes.cpp
                       ${PROJECT_SOURCE_DIR}/sweep/plan.cpp ${PROJECT_SOURCE_DIR}/sweep/study_contenders.cpp)
set(fuzz_sweep_libs polywall_sim)

set(POLYWALL_FUZZ_TARGETS scenario png npy sweep CACHE INTERNAL "")
add_custom_target(polywall_fuzzers)
foreach(name ${POLYWALL_FUZZ_TARGETS})
  # Compiled once for both the libFuzzer binary and the replay, which the sanitizer build has side by side.
  add_library(fuzz_${name}_objects OBJECT ${fuzz_${name}_sources})
  target_link_libraries(fuzz_${name}_objects PUBLIC ${fuzz_${name}_libs} nlohmann_json::nlohmann_json fmt::fmt
                        Threads::Threads polywall_warnings)
  target_include_directories(fuzz_${name}_objects PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(fuzz_${name}_objects PRIVATE
                             POLYWALL_FUZZ_NPY_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/npy_scenario.json"
                             POLYWALL_FUZZ_SWEEP_BASE="${PROJECT_SOURCE_DIR}/tests/sweep/tiny.json")
  if(POLYWALL_FUZZ)
    add_executable(fuzz_${name})
    target_link_libraries(fuzz_${name} PRIVATE fuzz_${name}_objects)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(polywall_fuzzers fuzz_${name})
  endif()
  if(POLYWALL_BUILD_TESTS)
    add_executable(fuzz_replay_${name} replay_main.cpp)
    target_link_libraries(fuzz_replay_${name} PRIVATE fuzz_${name}_objects)
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    add_test(NAME fuzz.regressions.${name} COMMAND fuzz_replay_${name} ${inputs})
    # Under the sanitizers (make test-sanitize) an allocation the fuzzers would call out of memory
    # (run_fuzzers.sh's -malloc_limit_mb=512) fails the replay too; other builds ignore the option.
    set_tests_properties(fuzz.regressions.${name} PROPERTIES LABELS fuzz
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:max_allocation_size_mb=512")
  endif()
endforeach()
