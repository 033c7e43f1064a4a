# The command line as a user meets it: the real binary, real files, exit codes and messages.
add_executable(app_test run_command_test.cpp untrusted_files_test.cpp)
target_link_libraries(app_test PRIVATE nlohmann_json::nlohmann_json fmt::fmt GTest::gtest_main polywall_warnings)
target_compile_definitions(app_test PRIVATE POLYWALL_EXE="$<TARGET_FILE:polywall>"
                                            POLYWALL_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(app_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(app_test polywall)
gtest_discover_tests(app_test PROPERTIES LABELS app)
