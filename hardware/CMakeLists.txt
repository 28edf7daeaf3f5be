# wltcl_hardware: device drivers, simulated devices on the real protocols, result publishing.
set(CMAKE_AUTOMOC ON)
add_library(wltcl_hardware
  src/common/pc_clock.cpp
  src/common/termination_signals.cpp
  include/wltcl/hardware/lidar/lakibeam_receiver.h
  src/modbus/register_server.cpp
  src/publishing/register_codec.cpp
  src/lidar/msop_packet.cpp
  src/publishing/result_block.cpp
  src/publishing/result_server.cpp
  src/publishing/plc_result_publisher.cpp
  src/lidar/lakibeam_receiver.cpp
  src/lidar/simulated_lakibeam.cpp
  src/lidar/lidar_emulator.cpp
  src/lidar/lakibeam_config.cpp
  src/lidar/lakibeam_overview.cpp
  src/lidar/lakibeam_http_stub.cpp
  include/wltcl/hardware/lidar/lakibeam_http_stub.h
  src/plc/plc_emulator.cpp
  src/plc/plc_client.cpp
  src/plc/plc_clock_mapping.cpp
  src/plc/platform_sweep.cpp
  src/plc/plc_link.cpp
  src/sweep/sweep_orchestrator.cpp
  src/sweep/truck_locating.cpp
  src/sweep/board_detail_sweep.cpp
  src/simulation/mesh_truck_options.cpp
  src/simulation/simulated_devices.cpp
  include/wltcl/hardware/plc/plc_link.h
)
add_library(wltcl::hardware ALIAS wltcl_hardware)
target_include_directories(wltcl_hardware PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(wltcl_hardware
  PUBLIC wltcl::core Qt6::Core Qt6::Network
  PRIVATE wltcl::warnings PkgConfig::MODBUS)
