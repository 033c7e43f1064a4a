# Report tests: ticks, legend placement, plots, HTML pieces; and the report opened in headless Chromium.
add_executable(polywall_report_tests
  ticks_test.cpp
  legend_test.cpp
  plot_test.cpp
  html_test.cpp
  figures_test.cpp
  summary_test.cpp
  sweep_data_test.cpp
  sweep_summary_test.cpp
  sweep_escaping_test.cpp
  heatmap_test.cpp
)
target_link_libraries(polywall_report_tests PRIVATE polywall_report polywall_test_common nlohmann_json::nlohmann_json
                      GTest::gmock GTest::gtest_main polywall_warnings)
gtest_discover_tests(polywall_report_tests PROPERTIES LABELS report)

# Runs the polywall binary, and Chromium on its report; the output folder (screenshot included) stays in
# the build tree: build-*/tests/report/chromium/.
if(TARGET polywall)
  add_executable(polywall_report_command_tests report_command_test.cpp sweep_report_command_test.cpp
                 report_names_test.cpp)
  target_link_libraries(polywall_report_command_tests PRIVATE polywall_render polywall_test_common
                        nlohmann_json::nlohmann_json GTest::gtest_main polywall_warnings)
  target_compile_definitions(polywall_report_command_tests PRIVATE
    POLYWALL_SMALL_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/small.json"
    POLYWALL_SWEEP_FIXTURE="${CMAKE_CURRENT_SOURCE_DIR}/sweep"
    POLYWALL_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(polywall_report_command_tests polywall)
  gtest_discover_tests(polywall_report_command_tests PROPERTIES LABELS report RUN_SERIAL TRUE)
endif()
