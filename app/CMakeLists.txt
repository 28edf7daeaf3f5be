# Thin entry points: argument parsing and wiring only; the work lives in the libraries.
add_executable(wltcl-cli
  cli/main.cpp
  cli/cli_command.cpp
  cli/info_command.cpp
  cli/locate_command.cpp
  cli/dataset_command.cpp
  cli/site_command.cpp
  cli/site_eval_command.cpp
  cli/calibrate_command.cpp
  cli/plc_command.cpp
  cli/scan_command.cpp
  cli/lidar_command.cpp
)
target_link_libraries(wltcl-cli PRIVATE wltcl::core wltcl::hardware Qt6::Core Qt6::Network
                      nlohmann_json::nlohmann_json wltcl::warnings)
target_compile_definitions(wltcl-cli PRIVATE WLTCL_VERSION="${PROJECT_VERSION}")
install(TARGETS wltcl-cli RUNTIME DESTINATION bin)

add_executable(wltcl-sim sim/main.cpp)
target_link_libraries(wltcl-sim PRIVATE wltcl::core wltcl::hardware Qt6::Core nlohmann_json::nlohmann_json wltcl::warnings)
target_compile_definitions(wltcl-sim PRIVATE WLTCL_VERSION="${PROJECT_VERSION}")
install(TARGETS wltcl-sim RUNTIME DESTINATION bin)

if(WLTCL_BUILD_GUI)
  add_executable(wltcl gui/main.cpp)
  target_link_libraries(wltcl PRIVATE wltcl::ui wltcl::warnings)
  target_compile_definitions(wltcl PRIVATE WLTCL_VERSION="${PROJECT_VERSION}")
  install(TARGETS wltcl RUNTIME DESTINATION bin)
endif()
