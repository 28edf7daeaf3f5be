wltcl_add_gtest(wltcl_hardware_publishing_test LABELS unit
  SOURCES publishing/register_codec_test.cpp
  LIBRARIES wltcl::hardware)
wltcl_add_gtest(wltcl_hardware_result_server_test LABELS integration
  SOURCES publishing/result_server_test.cpp publishing/plc_result_publisher_test.cpp
  LIBRARIES wltcl::hardware PkgConfig::MODBUS)
wltcl_add_gtest(wltcl_hardware_lidar_test LABELS unit
  SOURCES lidar/msop_packet_test.cpp
  LIBRARIES wltcl::hardware)

wltcl_add_gtest(wltcl_hardware_udp_test QT_MAIN LABELS integration
  SOURCES lidar/lakibeam_udp_test.cpp lidar/lakibeam_config_test.cpp
  LIBRARIES wltcl::hardware)
wltcl_add_gtest(wltcl_hardware_plc_test LABELS integration
  SOURCES plc/plc_emulator_test.cpp plc/plc_client_test.cpp plc/platform_sweep_test.cpp plc/plc_link_test.cpp
  LIBRARIES wltcl::hardware PkgConfig::MODBUS)
wltcl_add_gtest(wltcl_hardware_external_clients_test LABELS integration
  SOURCES publishing/external_clients_test.cpp
  LIBRARIES wltcl::hardware)

# Whole scans against the simulated devices: real UDP and Modbus TCP on loopback.
wltcl_add_gtest(wltcl_hardware_sweep_test QT_MAIN LABELS integration slow
  SOURCES sweep/sweep_orchestrator_test.cpp sweep/locate_truck_test.cpp sweep/board_detail_sweep_test.cpp
  LIBRARIES wltcl::hardware)

# libFuzzer target for the MSOP parser, built with clang++ (the project itself may build with GCC)
# from the parser's own source, and run briefly in the test suite.
option(WLTCL_FUZZ "Build the MSOP packet fuzzer with clang++ and run it briefly in ctest" ON)
if(WLTCL_FUZZ)
  find_program(WLTCL_CLANGXX NAMES clang++ clang++-14)
  if(WLTCL_CLANGXX)
    set(fuzzer "${PROJECT_BINARY_DIR}/bin/wltcl_msop_fuzzer")
    set(fuzz_sources ${PROJECT_SOURCE_DIR}/hardware/src/lidar/msop_packet.cpp
                     ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/msop_fuzzer.cpp)
    add_custom_command(OUTPUT "${fuzzer}"
      COMMAND "${WLTCL_CLANGXX}" -std=c++17 -O1 -g -fno-omit-frame-pointer
              -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
              -I${PROJECT_SOURCE_DIR}/hardware/include ${fuzz_sources} -o "${fuzzer}"
      DEPENDS ${fuzz_sources} ${PROJECT_SOURCE_DIR}/hardware/include/wltcl/hardware/lidar/msop_packet.h
      COMMENT "Building the MSOP fuzzer with clang++ and libFuzzer")
    add_custom_target(wltcl_msop_fuzzer ALL DEPENDS "${fuzzer}")
    add_test(NAME wltcl_msop_fuzzer_short_run COMMAND "${fuzzer}" -runs=30000 -max_total_time=60 -seed=1 -max_len=2048 -rss_limit_mb=2048)
    set_tests_properties(wltcl_msop_fuzzer_short_run PROPERTIES LABELS unit TIMEOUT 300)
  else()
    message(STATUS "WLTCL_FUZZ: no clang++ found, the MSOP fuzzer is not built")
  endif()
endif()
