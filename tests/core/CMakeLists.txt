wltcl_add_gtest(wltcl_core_io_test LABELS unit
  SOURCES io/cloud_io_test.cpp io/atomic_file_test.cpp
  LIBRARIES wltcl::core)
