wltcl_add_gtest(wltcl_hardware_publishing_test LABELS unit
  SOURCES publishing/register_codec_test.cpp
  LIBRARIES wltcl::hardware)
wltcl_add_gtest(wltcl_hardware_lidar_test LABELS unit
  SOURCES lidar/msop_packet_test.cpp
  LIBRARIES wltcl::hardware)
