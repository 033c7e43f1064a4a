# Simulation core tests. The paper scenarios end to end are labelled slow too (seconds, not milliseconds),
# so the sanitizer build can leave them out.
add_executable(sim_test
  terms_test.cpp
  repulsion_grid_test.cpp
  scenario_numbers_test.cpp
  fast_exp_test.cpp
  fast_atan_test.cpp
  obstacle_distances_test.cpp
  stuck_test.cpp
  metrics_table_test.cpp
  error_test.cpp
  mps_test.cpp
  navigation_field_test.cpp
  safety_solver_test.cpp
  safety_test.cpp
  safety_scenario_test.cpp
  runaway_test.cpp
  orca_test.cpp
)
target_link_libraries(sim_test PRIVATE polywall_sim polywall_test_common nlohmann_json::nlohmann_json fmt::fmt
                      GTest::gtest_main polywall_warnings)
target_compile_definitions(sim_test PRIVATE POLYWALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(sim_test PROPERTIES LABELS sim)

add_executable(sim_paper_test paper_scenarios_test.cpp)
target_link_libraries(sim_paper_test PRIVATE polywall_sim GTest::gtest_main polywall_warnings)
target_compile_definitions(sim_paper_test PRIVATE POLYWALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# One CTest entry for the whole binary: a list-valued LABELS does not survive gtest_discover_tests.
add_test(NAME sim.paper_scenarios COMMAND sim_paper_test)
set_tests_properties(sim.paper_scenarios PROPERTIES LABELS "sim;slow")

# The MPS pressure on the paper's three obstacles, 3000 steps of 1600 robots per solve (seconds).
add_executable(sim_mps_paper_test mps_paper_test.cpp)
target_link_libraries(sim_mps_paper_test PRIVATE polywall_sim fmt::fmt GTest::gtest_main polywall_warnings)
target_compile_definitions(sim_mps_paper_test PRIVATE POLYWALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME sim.mps_paper COMMAND sim_mps_paper_test)
set_tests_properties(sim.mps_paper PROPERTIES LABELS "sim;slow")

# The whole step against an independent NumPy implementation of docs/model.md, on the small command-line
# scenario (36 robots), for each method; and with a wall law too weak to keep robots out, so that the
# wall-collision counts and a minimum inside the obstacle are checked as well.
foreach(method potential polygon_wall)
  add_test(NAME sim.reference_model.${method}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reference_model.py
                   ${PROJECT_SOURCE_DIR}/tests/app/small.json ${method} 200 --compare $<TARGET_FILE:polywall>)
endforeach()
add_test(NAME sim.reference_model.wall_contact
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reference_model.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/wall_contact.json polygon_wall 300 --compare $<TARGET_FILE:polywall>)
# The safety filter's step against the reference's own (its QP solved by enumeration), with both methods,
# robots held at the wall margin and pairs at theirs.
foreach(method potential polygon_wall)
  add_test(NAME sim.reference_model.safety_${method}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reference_model.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/safety_contact.json ${method} 150 --compare $<TARGET_FILE:polywall>)
endforeach()
set_tests_properties(sim.reference_model.potential sim.reference_model.polygon_wall sim.reference_model.wall_contact
                     sim.reference_model.safety_potential sim.reference_model.safety_polygon_wall
                     PROPERTIES LABELS sim)

# ORCA's step against an independent implementation of its section of docs/model.md (36 robots, a notched
# block and a circle, 300 steps through the fallback): every saved position within 1e-9.
add_test(NAME sim.orca_reference
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/orca_reference.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/orca_concave.json 300 --compare $<TARGET_FILE:polywall>)
set_tests_properties(sim.orca_reference PROPERTIES LABELS sim)
# The paper diamond's whole run, where the fallback never runs (docs/model.md, "How exact"): a minute or two.
add_test(NAME sim.orca_reference_paper_diamond
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/orca_reference.py
                 ${PROJECT_SOURCE_DIR}/scenarios/paper-diamond.json 3000 --whole --compare $<TARGET_FILE:polywall>)
set_tests_properties(sim.orca_reference_paper_diamond PROPERTIES LABELS "sim;slow" TIMEOUT 900)

# control.safety "none", control.guidance "straight" and missing keys: the bytes polywall wrote before the
# filter and the field existed.
add_test(NAME sim.stages_off_bytes
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stages_off_check.py $<TARGET_FILE:polywall>)
set_tests_properties(sim.stages_off_bytes PROPERTIES LABELS sim)

# The safety filter over whole runs of the suite's u-trap and star, both methods (tens of seconds).
add_executable(sim_safety_suite_test safety_suite_test.cpp)
target_link_libraries(sim_safety_suite_test PRIVATE polywall_sim fmt::fmt GTest::gtest_main polywall_warnings)
target_compile_definitions(sim_safety_suite_test PRIVATE POLYWALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME sim.safety_suite COMMAND sim_safety_suite_test)
set_tests_properties(sim.safety_suite PROPERTIES LABELS "sim;slow")

# Whole runs with the safety filter and the navigation field (u-trap, narrow gap) and its thread-count
# determinism at 25,600 robots (tens of seconds).
add_executable(sim_guidance_runs_test guidance_runs_test.cpp)
target_link_libraries(sim_guidance_runs_test PRIVATE polywall_sim nlohmann_json::nlohmann_json GTest::gtest_main
                      polywall_warnings)
target_compile_definitions(sim_guidance_runs_test PRIVATE POLYWALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME sim.guidance_runs COMMAND sim_guidance_runs_test)
set_tests_properties(sim.guidance_runs PROPERTIES LABELS "sim;slow")

# The liveness stage: a hand-made head-on pair and robots pinned at a face get out with the margins kept
# (milliseconds), and its thread-count determinism at 25,600 robots (seconds).
add_executable(sim_liveness_test liveness_test.cpp)
target_link_libraries(sim_liveness_test PRIVATE polywall_sim nlohmann_json::nlohmann_json GTest::gtest_main
                      polywall_warnings)
target_compile_definitions(sim_liveness_test PRIVATE POLYWALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME sim.liveness COMMAND sim_liveness_test)
set_tests_properties(sim.liveness PROPERTIES LABELS "sim")

# Whole runs with the stage: the potential method's diamond turned 90° passed, the paper's diamond the same
# bits (seconds).
add_executable(sim_liveness_runs_test liveness_runs_test.cpp)
target_link_libraries(sim_liveness_runs_test PRIVATE polywall_sim nlohmann_json::nlohmann_json GTest::gtest_main
                      polywall_warnings)
target_compile_definitions(sim_liveness_runs_test PRIVATE POLYWALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME sim.liveness_runs COMMAND sim_liveness_runs_test)
set_tests_properties(sim.liveness_runs PROPERTIES LABELS "sim;slow")
