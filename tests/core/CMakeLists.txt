add_library(wltcl_test_support STATIC support/synthetic_clouds.cpp)
target_include_directories(wltcl_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wltcl_test_support PUBLIC wltcl::core PRIVATE wltcl::warnings)

wltcl_add_gtest(wltcl_core_common_test LABELS unit
  SOURCES common/point_array_test.cpp
  LIBRARIES wltcl::core)
wltcl_add_gtest(wltcl_core_io_test LABELS unit
  SOURCES io/cloud_io_test.cpp io/atomic_file_test.cpp io/mutated_input_test.cpp
  LIBRARIES wltcl::core)
wltcl_add_gtest(wltcl_core_measurement_test LABELS unit
  SOURCES measurement/sweep_coverage_test.cpp
  LIBRARIES wltcl::core)
wltcl_add_gtest(wltcl_core_line_detection_test LABELS unit
  SOURCES line_detection/input_preparation_test.cpp line_detection/point_features_test.cpp
          line_detection/nearest_neighbours_test.cpp line_detection/box_hierarchy_test.cpp
          line_detection/regions_test.cpp line_detection/contours_test.cpp
  LIBRARIES wltcl_test_support)
wltcl_add_gtest(wltcl_core_keypoints_test LABELS unit
  SOURCES keypoints/line_fusion_test.cpp keypoints/edge_selection_test.cpp
          keypoints/locator_parameters_test.cpp keypoints/compartment_locator_test.cpp
          keypoints/plane_labels_test.cpp keypoints/end_profile_test.cpp keypoints/far_top_rail_test.cpp
          keypoints/result_confidence_test.cpp keypoints/vehicle_levelling_test.cpp
  LIBRARIES wltcl_test_support)
wltcl_add_gtest(wltcl_core_evaluation_test LABELS unit
  SOURCES evaluation/add_metric_test.cpp simulation/scanner_test.cpp
          simulation/real_truck_mesh_test.cpp
  LIBRARIES wltcl_test_support)
wltcl_add_gtest(wltcl_core_synthetic_benchmark_test LABELS integration
  SOURCES evaluation/synthetic_benchmark_test.cpp
  LIBRARIES wltcl_test_support)
wltcl_add_gtest(wltcl_core_independent_scenes_test LABELS integration
  SOURCES evaluation/independent_scenes_test.cpp
  LIBRARIES wltcl_test_support)
wltcl_add_gtest(wltcl_core_world_frame_test LABELS unit
  SOURCES world_frame/world_frame_test.cpp world_frame/vehicle_presence_test.cpp
          world_frame/known_circle_fit_test.cpp world_frame/board_fit_test.cpp
          world_frame/board_detail_plan_test.cpp world_frame/locate_sweep_plan_test.cpp
  LIBRARIES wltcl_test_support)
wltcl_add_gtest(wltcl_core_calibration_test LABELS unit
  SOURCES calibration/calibration_test.cpp calibration/streaming_test.cpp
          calibration/real_recording_test.cpp
  LIBRARIES wltcl_test_support ZLIB::ZLIB)

# libFuzzer target for the readers of user files (site, locator parameters, calibration, board
# boxes, raw sweeps, PCD and PLY headers).
get_target_property(eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
file(GLOB_RECURSE core_headers ${PROJECT_SOURCE_DIR}/core/include/wltcl/core/*.h)
wltcl_add_fuzzer(wltcl_file_readers_fuzzer RUNS 50000 MAX_LEN 4096
  SOURCES ${PROJECT_SOURCE_DIR}/core/src/world_frame/site_file.cpp
          ${PROJECT_SOURCE_DIR}/core/src/keypoints/locator_parameters.cpp
          ${PROJECT_SOURCE_DIR}/core/src/io/json_document.cpp
          ${PROJECT_SOURCE_DIR}/core/src/io/atomic_file.cpp
          ${PROJECT_SOURCE_DIR}/core/src/io/pcd_header_check.cpp
          ${PROJECT_SOURCE_DIR}/core/src/io/ply_header_check.cpp
          ${PROJECT_SOURCE_DIR}/core/src/calibration/calibration_file.cpp
          ${PROJECT_SOURCE_DIR}/core/src/world_frame/board_boxes_file.cpp
          ${PROJECT_SOURCE_DIR}/core/src/measurement/raw_sweep_file.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/file_readers_fuzzer.cpp
  INCLUDES ${PROJECT_SOURCE_DIR}/core/include ${eigen_includes} ${PCL_INCLUDE_DIRS}
  DEPENDS ${core_headers}
  LIBS -lz)
