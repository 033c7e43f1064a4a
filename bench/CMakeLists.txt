# One benchmark binary: every bench/*_bench.cpp, each file one layer's figures.
file(GLOB POLYWALL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(polywall_bench ${POLYWALL_BENCH_SOURCES})
target_link_libraries(polywall_bench PRIVATE polywall_sweep polywall_report polywall_render polywall_sim benchmark::benchmark_main
                      fmt::fmt polywall_warnings)
target_compile_definitions(polywall_bench PRIVATE POLYWALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# polywall's ORCA beside RVO2 2.0.3, built from a source folder outside the repository that the user gives
# (`make bench-rvo2 RVO2_DIR=...`): RVO2 is Apache-2.0 and not a Debian package, so it is never vendored.
# Its sources get -O2 and one thread (no OpenMP), as RVO2's own figures in docs/orca.md were measured.
set(POLYWALL_RVO2_DIR "" CACHE PATH "RVO2 source folder (its src/ holds RVOSimulator.h) for polywall_rvo2_compare")
if(POLYWALL_RVO2_DIR)
  file(GLOB POLYWALL_RVO2_SOURCES ${POLYWALL_RVO2_DIR}/src/*.cc)
  if(NOT POLYWALL_RVO2_SOURCES)
    message(FATAL_ERROR "POLYWALL_RVO2_DIR=${POLYWALL_RVO2_DIR}: no src/*.cc there (expected RVO2's source folder)")
  endif()
  set_source_files_properties(${POLYWALL_RVO2_SOURCES} PROPERTIES COMPILE_OPTIONS "-O2;-w")
  add_executable(polywall_rvo2_compare rvo2_compare.cpp ${POLYWALL_RVO2_SOURCES})
  target_include_directories(polywall_rvo2_compare PRIVATE ${POLYWALL_RVO2_DIR}/src)
  target_compile_definitions(polywall_rvo2_compare PRIVATE RVO_STATIC_DEFINE)
  target_link_libraries(polywall_rvo2_compare PRIVATE polywall_sim nlohmann_json::nlohmann_json fmt::fmt)
endif()
