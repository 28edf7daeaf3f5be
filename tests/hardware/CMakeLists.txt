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
  SOURCES sweep/sweep_orchestrator_test.cpp sweep/locate_truck_test.cpp
  LIBRARIES wltcl::hardware)
