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
  SOURCES plc/plc_emulator_test.cpp plc/plc_client_test.cpp plc/platform_sweep_test.cpp plc/plc_link_test.cpp plc/plc_clock_mapping_test.cpp
  LIBRARIES wltcl::hardware PkgConfig::MODBUS)
wltcl_add_gtest(wltcl_hardware_external_clients_test LABELS integration
  SOURCES publishing/external_clients_test.cpp
  LIBRARIES wltcl::hardware)

# Whole scans against the simulated devices: real UDP and Modbus TCP on loopback.
wltcl_add_gtest(wltcl_hardware_sweep_test QT_MAIN LABELS integration slow
  SOURCES sweep/sweep_orchestrator_test.cpp sweep/locate_truck_test.cpp sweep/board_detail_sweep_test.cpp
  LIBRARIES wltcl::hardware)

# libFuzzer target for the MSOP parser.
wltcl_add_fuzzer(wltcl_msop_fuzzer RUNS 30000 MAX_LEN 2048
  SOURCES ${PROJECT_SOURCE_DIR}/hardware/src/lidar/msop_packet.cpp ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/msop_fuzzer.cpp
  INCLUDES ${PROJECT_SOURCE_DIR}/hardware/include
  DEPENDS ${PROJECT_SOURCE_DIR}/hardware/include/wltcl/hardware/lidar/msop_packet.h)

# libFuzzer target for the result server's request path: raw bytes on its Modbus TCP port.
wltcl_add_fuzzer(wltcl_result_server_fuzzer RUNS 1000 MAX_LEN 300
  SOURCES ${PROJECT_SOURCE_DIR}/hardware/src/modbus/register_server.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/result_server_fuzzer.cpp
  INCLUDES ${PROJECT_SOURCE_DIR}/hardware/include ${MODBUS_INCLUDE_DIRS}
  DEPENDS ${PROJECT_SOURCE_DIR}/hardware/include/wltcl/hardware/modbus/register_server.h
  LIBS ${MODBUS_LDFLAGS} -pthread)

# libFuzzer target for the LiDAR's HTTP answers (the overview), built against Qt6Core.
get_target_property(qt_core_includes Qt6::Core INTERFACE_INCLUDE_DIRECTORIES)
wltcl_add_fuzzer(wltcl_lidar_http_fuzzer RUNS 30000 MAX_LEN 2048
  SOURCES ${PROJECT_SOURCE_DIR}/hardware/src/lidar/lakibeam_overview.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/lidar_http_fuzzer.cpp
  INCLUDES ${PROJECT_SOURCE_DIR}/hardware/include ${qt_core_includes}
  DEPENDS ${PROJECT_SOURCE_DIR}/hardware/include/wltcl/hardware/lidar/lakibeam_config.h
  LIBS -fPIC $<TARGET_FILE:Qt6::Core>)
