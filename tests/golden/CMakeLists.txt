# The image comparison's own tests (label render), and the golden-image regression tests (label golden).

pkg_check_modules(POLYWALL_TEST_CAIRO REQUIRED IMPORTED_TARGET cairo)

add_executable(polywall_diff_tests image_diff_test.cpp diff_command_test.cpp disc_scene.cpp)
target_link_libraries(polywall_diff_tests PRIVATE polywall_render polywall_test_common
                      PkgConfig::POLYWALL_TEST_CAIRO nlohmann_json::nlohmann_json GTest::gtest_main polywall_warnings)
# The command tests run the real binary, as a user would.
add_dependencies(polywall_diff_tests polywall)
gtest_discover_tests(polywall_diff_tests PROPERTIES LABELS render)

# --- Golden images -------------------------------------------------------------------------------------

add_executable(polywall_golden_render golden_render.cpp)
target_link_libraries(polywall_golden_render PRIVATE polywall_report polywall_render polywall_sim fmt::fmt
                      polywall_warnings)
add_dependencies(polywall_golden_render polywall)  # the tests diff through the binary

# Everything a golden's pixels depend on besides the code, pinned for the tests and update-golden alike:
# - llvmpipe, rasterising on the calling thread, so neither the driver nor the core count can vary;
# - a fontconfig that knows no fonts (fonts.conf.in): text must not depend on it, and this proves it.
set(POLYWALL_GOLDEN_FONT_CACHE ${CMAKE_CURRENT_BINARY_DIR}/fontconfig-cache)
configure_file(fonts.conf.in ${CMAKE_CURRENT_BINARY_DIR}/fonts.conf @ONLY)
set(POLYWALL_GOLDEN_ENV LP_NUM_THREADS=0 GALLIUM_DRIVER=llvmpipe
    FONTCONFIG_FILE=${CMAKE_CURRENT_BINARY_DIR}/fonts.conf)

# The same on the renderer's own anti-aliasing; it needs a GL context (OSMesa's llvmpipe). Nothing is
# pinned: each test compares two images drawn in one process, whatever the driver and fonts.
add_executable(polywall_render_diff_tests render_diff_test.cpp)
target_link_libraries(polywall_render_diff_tests PRIVATE polywall_render polywall_test_common fmt::fmt
                      GTest::gtest_main polywall_warnings)
gtest_discover_tests(polywall_render_diff_tests PROPERTIES LABELS render)

# Per-golden thresholds default to `polywall diff`'s own (3 levels per channel, no differing pixel), so
# a test fails exactly when a user's `polywall diff` would.
set(POLYWALL_GOLDEN_TOLERANCE 3)
set(POLYWALL_GOLDEN_RATIO 0)

add_custom_target(update-golden)

# polywall_golden_test(NAME SCENARIO file.json KIND kind [TOLERANCE levels] [RATIO fraction])
# Declares the CTest test golden.NAME, which draws KIND from SCENARIO and diffs it against
# tests/golden/NAME.png, leaving Testing/Temporary/golden/NAME/{actual,diff}.png when they differ;
# and the target update-golden-NAME (part of update-golden), which draws that golden again.
function(polywall_golden_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SCENARIO;KIND;TOLERANCE;RATIO" "")
  if(NOT DEFINED arg_TOLERANCE)
    set(arg_TOLERANCE ${POLYWALL_GOLDEN_TOLERANCE})
  endif()
  if(NOT DEFINED arg_RATIO)
    set(arg_RATIO ${POLYWALL_GOLDEN_RATIO})
  endif()
  set(scenario ${CMAKE_CURRENT_SOURCE_DIR}/${arg_SCENARIO})
  set(golden ${CMAKE_CURRENT_SOURCE_DIR}/${name}.png)
  add_test(NAME golden.${name}
           COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:polywall_golden_render> -DPOLYWALL=$<TARGET_FILE:polywall>
                   -DSCENARIO=${scenario} -DKIND=${arg_KIND} -DGOLDEN=${golden}
                   -DOUT_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary/golden/${name}
                   -DTOLERANCE=${arg_TOLERANCE} -DRATIO=${arg_RATIO} -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_check.cmake)
  set_tests_properties(golden.${name} PROPERTIES LABELS golden ENVIRONMENT "${POLYWALL_GOLDEN_ENV}")
  add_custom_target(update-golden-${name}
                    COMMAND ${CMAKE_COMMAND} -E env ${POLYWALL_GOLDEN_ENV} $<TARGET_FILE:polywall_golden_render>
                            ${scenario} ${arg_KIND} ${golden}
                    COMMAND ${CMAKE_COMMAND} -E echo "wrote ${golden}: look at it before committing it"
                    VERBATIM)
  add_dependencies(update-golden-${name} polywall_golden_render)
  add_dependencies(update-golden update-golden-${name})
endfunction()

polywall_golden_test(snapshot_potential SCENARIO golden-diamond.json KIND snapshot_potential)
polywall_golden_test(snapshot_polygon_wall SCENARIO golden-diamond.json KIND snapshot_polygon_wall)
polywall_golden_test(trajectories_polygon_wall SCENARIO golden-diamond.json KIND trajectories_polygon_wall)
polywall_golden_test(side_by_side SCENARIO golden-diamond.json KIND side_by_side)
polywall_golden_test(distance_polygon_wall SCENARIO golden-diamond.json KIND distance_polygon_wall)
polywall_golden_test(compare_min_wall SCENARIO golden-diamond.json KIND compare_min_wall)
# The report's snapshot grid (zoom panels on the right) and its zoomed overlays (issue 25).
polywall_golden_test(grid SCENARIO golden-diamond.json KIND grid)
polywall_golden_test(trajectories_zoom SCENARIO golden-diamond.json KIND trajectories_zoom)
# The robustness section's heat map, from the report tests' hand-made sweep folder (no simulation).
polywall_golden_test(heatmap_min_wall SCENARIO ../report/sweep KIND heatmap_min_wall)

# The helper's own failure path: a golden of the other method must fail, print the figures and name the
# actual and diff images it left behind.
add_test(NAME golden.mismatch_is_reported
         COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:polywall_golden_render> -DPOLYWALL=$<TARGET_FILE:polywall>
                 -DSCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/golden-diamond.json -DKIND=snapshot_polygon_wall
                 -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/snapshot_potential.png
                 -DOUT_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary/golden/mismatch_is_reported
                 -DTOLERANCE=${POLYWALL_GOLDEN_TOLERANCE} -DRATIO=${POLYWALL_GOLDEN_RATIO}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_check.cmake)
set_tests_properties(golden.mismatch_is_reported PROPERTIES LABELS golden ENVIRONMENT "${POLYWALL_GOLDEN_ENV}"
                     PASS_REGULAR_EXPRESSION "DIFFER.*actual: +[^\n]*/mismatch_is_reported/actual\\.png.*diff: +[^\n]*/mismatch_is_reported/diff\\.png")
