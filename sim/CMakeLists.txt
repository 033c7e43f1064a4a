add_library(polywall_sim
  neighbour_grid.cpp
  forces.cpp
  repulsion.cpp
  mps.cpp
  nominal_input.cpp
  navigation_field.cpp
  field_held.cpp
  safety_solver.cpp
  safety.cpp
  liveness.cpp
  metrics.cpp
  metrics_table.cpp
  step_pool.cpp
  orca_obstacles.cpp
  orca_lines.cpp
  orca_lp.cpp
  orca.cpp
  orca_pairs.cpp
  orca_method.cpp
  simulation.cpp
  side_by_side.cpp
  replay.cpp
  contenders.cpp
  trajectory.cpp
  runaway.cpp
)
target_include_directories(polywall_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(polywall_sim PUBLIC polywall_scenario Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json fmt::fmt
                      Threads::Threads polywall_warnings)
# No fused multiply-add contraction: the AVX2 and the baseline build of the repulsion kernel must round
# alike, so results do not depend on the CPU (ISO C++ mode already implies it; this states it).
# -fno-trapping-math and -fno-math-errno: nothing here reads floating-point exception flags or errno, and
# without them GCC keeps a branch for every comparison, min/max or sqrt that might set one, so loops with a
# clamp, a cutoff or a norm do not vectorise. Neither changes a result.
# -fopenmp-simd: `#pragma omp simd` marks a few min/max reductions as free to vectorise (no OpenMP runtime).
target_compile_options(polywall_sim PRIVATE -ffp-contract=off -fno-trapping-math -fno-math-errno -fopenmp-simd)
# clang (the sanitized and fuzzing builds) does not vectorise those loops, and warns for each.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  target_compile_options(polywall_sim PRIVATE -Wno-pass-failed)
endif()
