# wltcl_core: every algorithm of the product. Eigen, PCL (no visualisation), Ceres; no Qt, no VTK.
add_library(wltcl_core
  src/common/point_array.cpp
  src/io/atomic_file.cpp
  src/io/json_document.cpp
  src/io/cloud_io.cpp
  src/io/pcd_header_check.cpp
  src/io/ply_header_check.cpp
  src/line_detection/input_preparation.cpp
  src/line_detection/point_set_pca.cpp
  src/line_detection/box_hierarchy.cpp
  src/line_detection/nearest_neighbours.cpp
  src/line_detection/point_features.cpp
  src/line_detection/region_growing.cpp
  src/line_detection/region_merging.cpp
  src/line_detection/binary_image.cpp
  src/line_detection/contour_segments.cpp
  src/line_detection/plane_lines.cpp
  src/line_detection/structural_filter.cpp
  src/line_detection/line_detector.cpp
  src/keypoints/line_fusion.cpp
  src/keypoints/edge_selection.cpp
  src/keypoints/cab_side.cpp
  src/keypoints/rail_reach.cpp
  src/keypoints/contour_completion.cpp
  src/keypoints/keypoint_labelling.cpp
  src/keypoints/loadable_region.cpp
  src/keypoints/plane_labels.cpp
  src/keypoints/locator_parameters.cpp
  src/keypoints/end_profile.cpp
  src/keypoints/far_top_rail.cpp
  src/keypoints/side_wall_body.cpp
  src/keypoints/cross_section_fit.cpp
  src/keypoints/vehicle_levelling.cpp
  src/keypoints/result_confidence.cpp
  src/keypoints/compartment_locator.cpp
  src/keypoints/locator_result_json.cpp
  src/measurement/measurement_model.cpp
  src/measurement/raw_sweep.cpp
  src/measurement/raw_sweep_file.cpp
  src/measurement/clock_mapper.cpp
  src/measurement/sweep_assembler.cpp
  src/measurement/sweep_coverage.cpp
  src/calibration/platform_calibration.cpp
  src/calibration/calibration_file.cpp
  src/calibration/board_finder.cpp
  src/world_frame/board_detail_plan.cpp
  src/world_frame/locate_sweep_plan.cpp
  src/world_frame/board_rim.cpp
  src/world_frame/known_circle_fit.cpp
  src/world_frame/reflector_fit.cpp
  src/world_frame/world_frame.cpp
  src/world_frame/parking_area.cpp
  src/world_frame/vehicle_presence.cpp
  src/world_frame/site_file.cpp
  src/world_frame/board_boxes_file.cpp
  src/world_frame/site_setup.cpp
  src/world_frame/selection_region.cpp
  src/geometry/cloud_transform.cpp
  src/world_frame/screen_selection.cpp
  src/simulation/triangle_mesh.cpp
  src/simulation/ray_caster.cpp
  src/simulation/truck_model.cpp
  src/simulation/rotating_scanner.cpp
  src/simulation/truck_scene.cpp
  src/simulation/gltf_mesh.cpp
  src/simulation/raw_sweep_simulator.cpp
  src/simulation/loading_bay.cpp
  src/simulation/site_survey.cpp
  src/evaluation/add_metric.cpp
  src/evaluation/evaluation_report.cpp
  src/evaluation/dataset.cpp
  src/evaluation/site_evaluation.cpp
)
add_library(wltcl::core ALIAS wltcl_core)

target_include_directories(wltcl_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(wltcl_core
  PUBLIC Eigen3::Eigen pcl_common
  PRIVATE wltcl::warnings pcl_io pcl_kdtree pcl_search pcl_filters pcl_sample_consensus
          pcl_segmentation Ceres::ceres nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
          embree TinyGLTF::TinyGLTF ZLIB::ZLIB)
# PCL and Eigen headers dominate compile time; a precompiled header pays for itself.
target_precompile_headers(wltcl_core PRIVATE
  <vector> <string> <Eigen/Core> <Eigen/Geometry> <pcl/point_cloud.h> <pcl/point_types.h>)
set_target_properties(wltcl_core PROPERTIES OUTPUT_NAME wltcl_core)
