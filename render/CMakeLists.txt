add_library(polywall_render
  output_file.cpp
)
target_include_directories(polywall_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(polywall_render PUBLIC polywall_sim PRIVATE fmt::fmt polywall_warnings)
