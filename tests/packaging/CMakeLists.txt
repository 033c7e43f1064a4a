# The installed tree and the .deb, used as a user would: from an empty folder, with nothing of the build or
# source tree on any path. Both reuse the build tree's install step (cmake --install, cpack): no rebuild.
# The sanitizer build has no Python module to install, so these stay out of it.
if(NOT TARGET polywall_python)
  return()
endif()
add_test(NAME packaging.install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install)
add_test(NAME packaging.deb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${CMAKE_CPACK_COMMAND} ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/deb)
set_tests_properties(packaging.install packaging.deb PROPERTIES LABELS packaging)
