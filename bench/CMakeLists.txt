# One benchmark binary: every bench/*_bench.cpp, each file one layer's figures.
file(GLOB POLYWALL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(polywall_bench ${POLYWALL_BENCH_SOURCES})
target_link_libraries(polywall_bench PRIVATE polywall_sweep polywall_report polywall_render polywall_sim benchmark::benchmark_main
                      fmt::fmt polywall_warnings)
target_compile_definitions(polywall_bench PRIVATE POLYWALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
