# How polywall is laid out once installed, and the same layout inside the build tree:
#   bin/polywall
#   lib/polywall/polywall-draw                                     (the drawing commands: app/draw_binary.h)
#   lib/python3/dist-packages/polywall.<abi>.so and polywall.pyi   (Debian's layout for the prefix)
#   share/polywall/fonts.conf                                      (the renderer's private fontconfig)
#   share/polywall/scenarios/paper-*.json                          (`polywall report`'s default)
#   share/man/man1/polywall.1                                      (written from the --help texts)
# Binaries find share/polywall from their own location (render/data_dir.h), so build/share/polywall is
# filled too, and everything built in build/ runs as it will once installed.
include(GNUInstallDirs)

set(POLYWALL_DATA_SUBDIR ${CMAKE_INSTALL_DATADIR}/polywall)
set(data ${PROJECT_BINARY_DIR}/${POLYWALL_DATA_SUBDIR})
set(fonts_conf ${PROJECT_SOURCE_DIR}/render/fonts.conf)
file(GLOB paper_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/paper-*.json)
set(data_files ${data}/fonts.conf)
foreach(f ${paper_scenarios})
  get_filename_component(name ${f} NAME)
  list(APPEND data_files ${data}/scenarios/${name})
endforeach()
add_custom_command(OUTPUT ${data_files}
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${data}/scenarios
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different ${fonts_conf} ${data}/fonts.conf
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different ${paper_scenarios} ${data}/scenarios/
                   DEPENDS ${fonts_conf} ${paper_scenarios}
                   COMMENT "share/polywall in the build tree")
add_custom_target(polywall_data ALL DEPENDS ${data_files})
add_dependencies(polywall_render polywall_data)

set(manpage ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_MANDIR}/man1/polywall.1)
add_custom_command(OUTPUT ${manpage}
                   COMMAND ${CMAKE_COMMAND} -DPOLYWALL_EXE=$<TARGET_FILE:polywall> -DOUT=${manpage}
                           -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/manpage.cmake
                   DEPENDS polywall ${CMAKE_CURRENT_SOURCE_DIR}/manpage.cmake
                   COMMENT "polywall.1 from polywall's --help texts")
add_custom_target(polywall_manpage ALL DEPENDS ${manpage})

install(TARGETS polywall RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS polywall_draw RUNTIME DESTINATION lib/polywall)
if(TARGET polywall_python)
  install(TARGETS polywall_python LIBRARY DESTINATION ${POLYWALL_PYTHON_INSTALL_DIR})
  install(FILES ${PROJECT_SOURCE_DIR}/python/polywall.pyi DESTINATION ${POLYWALL_PYTHON_INSTALL_DIR})
endif()
install(FILES ${fonts_conf} DESTINATION ${POLYWALL_DATA_SUBDIR})
install(FILES ${paper_scenarios} DESTINATION ${POLYWALL_DATA_SUBDIR}/scenarios)
install(FILES ${manpage} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# `make deb`: a .deb for /usr. Its Depends are what the installed files need at run time: the shared
# libraries' packages, which dpkg-shlibdeps reads off the binaries, and what polywall runs or reads
# without linking it.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME polywall)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "swarm obstacle avoidance: the potential and polygon_wall methods compared")
set(CPACK_PACKAGE_DESCRIPTION
    "polywall simulates, draws and reports the obstacle-avoidance methods of Shibahara & Sawada for a robot "
    "swarm, off-screen, and offers its simulation core to Python as the polywall module.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/deb)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "polywall developers <polywall@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# fonts.conf names the DejaVu fonts; reports encode video through the ffmpeg command; --gl egl needs Mesa's
# EGL driver; the module is built for Debian 12's python3 (3.11) and returns numpy arrays.
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "fonts-dejavu-core, ffmpeg, libegl-mesa0, python3 (>= 3.11), python3 (<< 3.12), python3-numpy")
include(CPack)
