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
  sweep_matrix_test.cpp
  sweep_escaping_test.cpp
  heatmap_test.cpp
  player_data_test.cpp
  contenders_test.cpp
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

# The in-page player in headless Chromium over the DevTools protocol (tests/common/cdp.py): positions
# against trajectory.npy, wheel, drag and click, no network, a clean console. Leaves its report and a
# screenshot in build-*/tests/report/player/.
if(TARGET polywall)
  add_test(NAME report.player
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/player_test.py $<TARGET_FILE:polywall>
                   ${CMAKE_CURRENT_BINARY_DIR}/player ${CMAKE_CURRENT_SOURCE_DIR}/small.json
                   ${PROJECT_SOURCE_DIR}/tests/app/small-mps.json)
  set_tests_properties(report.player PROPERTIES LABELS report RUN_SERIAL TRUE
                       ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
endif()
# A sweep's kept runs: heat-map cells lead to each run's player page, which draws its trajectory.npy.
if(TARGET polywall)
  add_test(NAME report.sweep_player
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_player_test.py $<TARGET_FILE:polywall>
                   ${CMAKE_CURRENT_BINARY_DIR}/sweep_player ${PROJECT_SOURCE_DIR}/tests/sweep/tiny-sweep.json)
  set_tests_properties(report.sweep_player PROPERTIES LABELS report RUN_SERIAL TRUE
                       ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
endif()
# Reports of 4 and 6 contenders: a colour mode any contender holds is offered, chosen with the keyboard,
# and the contenders without it are drawn plain with a note. Leaves screenshots in
# build-*/tests/report/contenders_player/.
if(TARGET polywall)
  add_test(NAME report.contenders_player
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/contenders_player_test.py $<TARGET_FILE:polywall>
                   ${CMAKE_CURRENT_BINARY_DIR}/contenders_player ${CMAKE_CURRENT_SOURCE_DIR}/small.json)
  set_tests_properties(report.contenders_player PROPERTIES LABELS report RUN_SERIAL TRUE
                       ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
endif()
