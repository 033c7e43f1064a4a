# The Python module under Debian's python3-pytest, against the built module and the polywall binary; and
# examples/notebook.py as a plain script. Not in the sanitizer build, which has no module (CMakeLists.txt).
if(NOT TARGET polywall_python)
  return()
endif()
set(POLYWALL_PYTHON_TEST_ENV PYTHONPATH=$<TARGET_FILE_DIR:polywall_python>
    POLYWALL_EXE=$<TARGET_FILE:polywall> PYTHONDONTWRITEBYTECODE=1)
add_test(NAME python.module
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider --basetemp=${CMAKE_CURRENT_BINARY_DIR}/tmp
                 ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python.notebook_example COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/notebook.py)
set_tests_properties(python.module python.notebook_example PROPERTIES LABELS python
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                     ENVIRONMENT "${POLYWALL_PYTHON_TEST_ENV}")
