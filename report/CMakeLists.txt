# The report layer: plots (Cairo + Pango) and the HTML comparison report.
pkg_check_modules(POLYWALL_REPORT_CAIRO REQUIRED IMPORTED_TARGET pangocairo cairo cairo-png cairo-svg)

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
  axis_names.cpp
  sweep_section.cpp
  report.cpp
)
target_include_directories(polywall_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(polywall_report PUBLIC polywall_render polywall_store polywall_sim
                      PRIVATE PkgConfig::POLYWALL_REPORT_CAIRO fmt::fmt nlohmann_json::nlohmann_json
                              polywall_warnings)
