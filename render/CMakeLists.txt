pkg_check_modules(POLYWALL_GL REQUIRED IMPORTED_TARGET osmesa egl)
pkg_check_modules(POLYWALL_TEXT REQUIRED IMPORTED_TARGET cairo pangocairo pangoft2 fontconfig)
pkg_check_modules(POLYWALL_PNG REQUIRED IMPORTED_TARGET libpng)

add_library(polywall_render
  png.cpp
  camera.cpp
  scene.cpp
  layout.cpp
  ticks.cpp
  sidecar.cpp
  backend.cpp
  gl_context_osmesa.cpp
  gl_context_egl.cpp
  gl_api.cpp
  gl_programs.cpp
  gl_painter.cpp
  data_dir.cpp
  fonts.cpp
  overlay.cpp
  grid.cpp
  renderer.cpp
  yuv.cpp
  video.cpp
  video_file.cpp
  image_diff.cpp
  colour_map.cpp
)
target_include_directories(polywall_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(polywall_render PUBLIC polywall_store polywall_sim
                      PRIVATE PkgConfig::POLYWALL_GL PkgConfig::POLYWALL_TEXT PkgConfig::POLYWALL_PNG
                              nlohmann_json::nlohmann_json fmt::fmt Threads::Threads ${CMAKE_DL_LIBS}
                              polywall_warnings)
