# The run store: files written and read back, runs found again.
add_executable(store_test store_test.cpp output_path_test.cpp pressure_npy_test.cpp field_file_test.cpp
                          imported_test.cpp)
target_link_libraries(store_test PRIVATE polywall_store polywall_sim nlohmann_json::nlohmann_json GTest::gtest_main
                      polywall_warnings)
target_compile_definitions(store_test PRIVATE POLYWALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(store_test PROPERTIES LABELS store)

# What a command plans for: each contender's own control (the MPS law, the filter, the field) counts.
add_executable(store_resources_test resources_test.cpp)
target_link_libraries(store_resources_test PRIVATE polywall_store polywall_sim polywall_test_common GTest::gtest_main
                      polywall_warnings)
target_include_directories(store_resources_test PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(store_resources_test PROPERTIES LABELS "store;scenario")
