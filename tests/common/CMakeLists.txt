# What the tests share: starting programs (the polywall binary above all) and scenarios made from JSON
# text through the real parser.
add_library(polywall_test_common STATIC process.cpp test_scenario.cpp)
target_link_libraries(polywall_test_common PUBLIC polywall_sim PRIVATE nlohmann_json::nlohmann_json
                      polywall_warnings)
target_include_directories(polywall_test_common PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(polywall_test_common PRIVATE POLYWALL_EXE="$<TARGET_FILE:polywall>"
                                                        POLYWALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
