wltcl_add_gtest(wltcl_hardware_publishing_test LABELS unit
  SOURCES publishing/register_codec_test.cpp
  LIBRARIES wltcl::hardware)
wltcl_add_gtest(wltcl_hardware_result_server_test LABELS integration
  SOURCES publishing/result_server_test.cpp publishing/plc_result_publisher_test.cpp
  LIBRARIES wltcl::hardware PkgConfig::MODBUS)
wltcl_add_gtest(wltcl_hardware_lidar_test LABELS unit
  SOURCES lidar/msop_packet_test.cpp
  LIBRARIES wltcl::hardware)

# Real UDP on loopback needs a Qt event loop: its own main.
add_executable(wltcl_hardware_udp_test lidar/lakibeam_udp_test.cpp support/qt_gtest_main.cpp)
target_link_libraries(wltcl_hardware_udp_test PRIVATE wltcl::hardware GTest::gtest wltcl::warnings)
gtest_discover_tests(wltcl_hardware_udp_test PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)
wltcl_add_gtest(wltcl_hardware_plc_test LABELS integration
  SOURCES plc/plc_emulator_test.cpp plc/plc_client_test.cpp plc/platform_sweep_test.cpp plc/plc_link_test.cpp
  LIBRARIES wltcl::hardware PkgConfig::MODBUS)
wltcl_add_gtest(wltcl_hardware_external_clients_test LABELS integration
  SOURCES publishing/external_clients_test.cpp
  LIBRARIES wltcl::hardware)

# Whole scans against the simulated devices: real UDP and Modbus TCP on loopback.
add_executable(wltcl_hardware_sweep_test sweep/sweep_orchestrator_test.cpp sweep/locate_truck_test.cpp support/qt_gtest_main.cpp)
target_link_libraries(wltcl_hardware_sweep_test PRIVATE wltcl::hardware GTest::gtest wltcl::warnings)
gtest_discover_tests(wltcl_hardware_sweep_test PROPERTIES LABELS "integration;slow" DISCOVERY_TIMEOUT 60)
