# The command line as a user meets it: the real binary, real files, exit codes and messages.
add_executable(app_test run_command_test.cpp output_folder_test.cpp)
target_link_libraries(app_test PRIVATE nlohmann_json::nlohmann_json fmt::fmt GTest::gtest_main polywall_warnings)
target_compile_definitions(app_test PRIVATE POLYWALL_EXE="$<TARGET_FILE:polywall>"
                                            POLYWALL_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(app_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(app_test polywall)
gtest_discover_tests(app_test PROPERTIES LABELS app)

# SIGKILL at 10 seeded random moments (the seed is printed) during run, render --video, report and sweep,
# on a 3 x 3 swarm (the sweep: its tests' twelve short runs); and an ffmpeg killed mid-video. Labelled
# slow: tens of seconds, and the sanitizers would add nothing that the kills test.
foreach(kind run render report ffmpeg sweep)
  set(input ${CMAKE_CURRENT_SOURCE_DIR}/kill_tiny.json)
  if(kind STREQUAL "sweep")
    set(input ${PROJECT_SOURCE_DIR}/tests/sweep/tiny-sweep.json)
  endif()
  add_test(NAME app.kill.${kind}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kill_test.py $<TARGET_FILE:polywall> ${input}
                   ${CMAKE_CURRENT_BINARY_DIR}/kill-${kind} ${kind})
  set_tests_properties(app.kill.${kind} PROPERTIES LABELS "app;slow")
endforeach()
