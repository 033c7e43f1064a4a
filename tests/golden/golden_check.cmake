# One golden test, run by ctest as `cmake -P`: draw the image again, compare it with the golden through
# `polywall diff`, and on a mismatch leave actual.png and diff.png where CI can keep them.
#
# -D variables: RENDER (polywall_golden_render), POLYWALL (the polywall binary), SCENARIO, KIND, GOLDEN,
# OUT_DIR, TOLERANCE (channel levels), RATIO (allowed differing ratio).
foreach(var RENDER POLYWALL SCENARIO KIND GOLDEN OUT_DIR TOLERANCE RATIO)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "golden_check.cmake: -D${var}=... is missing")
  endif()
endforeach()

set(actual ${OUT_DIR}/actual.png)
set(diff ${OUT_DIR}/diff.png)
file(REMOVE ${actual} ${diff})
file(MAKE_DIRECTORY ${OUT_DIR})

execute_process(COMMAND ${RENDER} ${SCENARIO} ${KIND} ${actual} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "drawing ${KIND} failed (exit ${rc}):\n${err}")
endif()
if(NOT EXISTS ${GOLDEN})
  message(FATAL_ERROR "no golden ${GOLDEN}; the image drawn now is ${actual}.\n"
                      "Run `make update-golden` and look at the new image before committing it.")
endif()

execute_process(COMMAND ${POLYWALL} diff ${GOLDEN} ${actual} --diff ${diff} --channel-tolerance ${TOLERANCE}
                        --max-differing-ratio ${RATIO}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(STATUS "${out}")
  file(REMOVE ${actual} ${diff})
  return()
endif()
message(FATAL_ERROR "${KIND} no longer matches its golden (polywall diff exit ${rc}):\n${out}${err}\n"
                    "  expected: ${GOLDEN}\n"
                    "  actual:   ${actual}\n"
                    "  diff:     ${diff}   (red: differs, yellow: anti-aliasing set aside)\n"
                    "If the change is intended, run `make update-golden` and look at every changed golden "
                    "before committing it.")
