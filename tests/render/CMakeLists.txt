add_executable(polywall_render_tests
  camera_test.cpp
  pixels_test.cpp
  contenders_grid_test.cpp
  png_test.cpp
  video_test.cpp
)
target_link_libraries(polywall_render_tests PRIVATE polywall_render polywall_sim polywall_test_common
                      nlohmann_json::nlohmann_json GTest::gtest_main polywall_warnings)
target_include_directories(polywall_render_tests PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(polywall_render_tests PROPERTIES LABELS render DISCOVERY_TIMEOUT 60)

# The command as a user runs it: the real binary.
add_executable(polywall_render_command_tests render_command_test.cpp)
target_link_libraries(polywall_render_command_tests PRIVATE polywall_test_common nlohmann_json::nlohmann_json
                      GTest::gtest_main polywall_warnings)
target_compile_definitions(polywall_render_command_tests PRIVATE POLYWALL_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(polywall_render_command_tests PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(polywall_render_command_tests polywall)
gtest_discover_tests(polywall_render_command_tests PROPERTIES LABELS render)
