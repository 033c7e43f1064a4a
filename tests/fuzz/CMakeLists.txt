# Fuzz targets (libFuzzer) and their regression replay.
#
# Every target is one LLVMFuzzerTestOneInput over the code it names. In the ordinary build each becomes a
# replay program that CTest runs over its regression inputs and seed corpus (label fuzz), so `make test`
# and `make test-sanitize` keep every input the fuzzer ever found. With POLYWALL_FUZZ (clang, its own
# build folder: `make fuzz`) each becomes a libFuzzer binary, fuzz_<name>, with ASan and UBSan.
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
                       ${PROJECT_SOURCE_DIR}/sweep/plan.cpp)
set(fuzz_sweep_libs polywall_sim)

set(POLYWALL_FUZZ_TARGETS scenario png npy sweep CACHE INTERNAL "")
add_custom_target(polywall_fuzzers)
foreach(name ${POLYWALL_FUZZ_TARGETS})
  if(POLYWALL_FUZZ)
    set(exe fuzz_${name})
  else()
    set(exe fuzz_replay_${name})
    list(APPEND fuzz_${name}_sources replay_main.cpp)
  endif()
  add_executable(${exe} ${fuzz_${name}_sources})
  target_link_libraries(${exe} PRIVATE ${fuzz_${name}_libs} nlohmann_json::nlohmann_json fmt::fmt Threads::Threads
                        polywall_warnings)
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${exe} PRIVATE
                             POLYWALL_FUZZ_NPY_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/npy_scenario.json"
                             POLYWALL_FUZZ_SWEEP_BASE="${PROJECT_SOURCE_DIR}/tests/sweep/tiny.json")
  if(POLYWALL_FUZZ)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    add_dependencies(polywall_fuzzers ${exe})
  else()
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    add_test(NAME fuzz.regressions.${name} COMMAND ${exe} ${inputs})
    set_tests_properties(fuzz.regressions.${name} PROPERTIES LABELS fuzz)
  endif()
endforeach()
