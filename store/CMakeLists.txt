# The run store: run files written and read back, atomic output files, finding runs again.
add_library(polywall_store
  output_file.cpp
  output_path.cpp
  output_folder.cpp
  run_files.cpp
  imported.cpp
  npy.cpp
  step_csv.cpp
  run_writer.cpp
  resources.cpp
  store.cpp
  field_file.cpp
)
target_include_directories(polywall_store PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(polywall_store PUBLIC polywall_sim nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt polywall_warnings)
