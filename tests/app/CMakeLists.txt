wltcl_add_gtest(wltcl_cli_test LABELS integration
  SOURCES cli_test.cpp cli_locate_test.cpp cli_site_test.cpp cli_plc_test.cpp cli_scan_test.cpp cli_runner.cpp
  LIBRARIES wltcl::core wltcl::hardware nlohmann_json::nlohmann_json)
add_dependencies(wltcl_cli_test wltcl-cli wltcl-sim)
target_include_directories(wltcl_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
