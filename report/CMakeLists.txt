# The report layer: plots (Cairo + Pango) and the HTML comparison report.
pkg_check_modules(POLYWALL_REPORT_CAIRO REQUIRED IMPORTED_TARGET pangocairo cairo cairo-png cairo-svg)

# player.js ships inside the binary, as a C++ raw string, so an installed polywall needs no data file for it.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/player.js)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/player.js POLYWALL_PLAYER_JS)
configure_file(player_js.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/player_js.cpp @ONLY)

add_library(polywall_report
  plot_ticks.cpp
  plot_layout.cpp
  plot_text.cpp
  plot_surface.cpp
  plot_draw.cpp
  plot_heatmap.cpp
  colour_map.cpp
  plot_distance.cpp
  plot_compare.cpp
  html_text.cpp
  html_assets.cpp
  html_tables.cpp
  html_verdict.cpp
  html_page.cpp
  html_summary.cpp
  render_figures.cpp
  sweep_data.cpp
  sweep_summary.cpp
  sweep_figures.cpp
  sweep_matrix.cpp
  axis_names.cpp
  sweep_section.cpp
  report.cpp
  player_data.cpp
  zoom_figures.cpp
  sweep_players.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/player_js.cpp
)
target_include_directories(polywall_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(polywall_report PUBLIC polywall_render polywall_store polywall_sim
                      PRIVATE PkgConfig::POLYWALL_REPORT_CAIRO fmt::fmt nlohmann_json::nlohmann_json
                              polywall_warnings)
