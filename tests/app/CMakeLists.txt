# The command line as a user meets it: the real binary, real files, exit codes and messages.
add_executable(app_test run_command_test.cpp transform_command_test.cpp generate_command_test.cpp
                        untrusted_files_test.cpp output_folder_test.cpp threads_test.cpp
                        mps_command_test.cpp safety_threads_test.cpp safety_render_test.cpp
                        contenders_command_test.cpp)
target_link_libraries(app_test PRIVATE polywall_test_common nlohmann_json::nlohmann_json fmt::fmt
                      GTest::gtest_main polywall_warnings)
target_compile_definitions(app_test PRIVATE POLYWALL_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(app_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(app_test polywall)
gtest_discover_tests(app_test PROPERTIES LABELS app)

# Every scenario of scenarios/suite/ validates and runs both methods. A short run is enough to show that
# (the full runs are `make suite`); the 10,000-robot one is labelled slow.
file(GLOB suite_files ${PROJECT_SOURCE_DIR}/scenarios/suite/*.json)
foreach(file ${suite_files})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME suite.${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/suite_file_check.sh $<TARGET_FILE:polywall> ${file} 50
                   ${CMAKE_CURRENT_BINARY_DIR}/suite-${name})
  if(name STREQUAL "big-swarm")
    set_tests_properties(suite.${name} PROPERTIES LABELS "app;suite;slow")
  else()
    set_tests_properties(suite.${name} PROPERTIES LABELS "app;suite")
  endif()
endforeach()

# And every scenario of scenarios/guided/ (the filter and the navigation field), the same way.
file(GLOB guided_files ${PROJECT_SOURCE_DIR}/scenarios/guided/*.json)
foreach(file ${guided_files})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME guided.${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/suite_file_check.sh $<TARGET_FILE:polywall> ${file} 50
                   ${CMAKE_CURRENT_BINARY_DIR}/guided-${name})
  set_tests_properties(guided.${name} PROPERTIES LABELS "app;suite")
endforeach()

# polywall maps no renderer library and hands render, report, diff and sweep to polywall-draw.
add_test(NAME app.lean_binary
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lean_binary_check.sh $<TARGET_FILE:polywall>
                 ${CMAKE_CURRENT_BINARY_DIR}/lean-binary)
set_tests_properties(app.lean_binary PROPERTIES LABELS app)

# SIGKILL at 10 seeded random moments (the seed is printed) during run, render --video, report and sweep,
# on a 3 x 3 swarm (the sweep: its tests' twelve short runs); an ffmpeg killed mid-video; and a run killed
# while it streams its frames. Labelled slow: tens of seconds, and the sanitizers would add nothing that
# the kills test.
foreach(kind run render report ffmpeg sweep stream)
  set(input ${CMAKE_CURRENT_SOURCE_DIR}/kill_tiny.json)
  if(kind STREQUAL "sweep")
    set(input ${PROJECT_SOURCE_DIR}/tests/sweep/tiny-sweep.json)
  endif()
  add_test(NAME app.kill.${kind}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kill_test.py $<TARGET_FILE:polywall> ${input}
                   ${CMAKE_CURRENT_BINARY_DIR}/kill-${kind} ${kind})
  set_tests_properties(app.kill.${kind} PROPERTIES LABELS "app;slow")
endforeach()

# `polywall run`'s streamed trajectory.npy read back by NumPy against a Simulation stepped in the test, and
# the memory estimate of streamed and kept frames.
add_executable(stream_test stream_test.cpp)
target_link_libraries(stream_test PRIVATE polywall_sim polywall_test_common fmt::fmt GTest::gtest_main
                      polywall_warnings)
target_compile_definitions(stream_test PRIVATE POLYWALL_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(stream_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(stream_test polywall)
gtest_discover_tests(stream_test PROPERTIES LABELS app)
