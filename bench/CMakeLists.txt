add_executable(wltcl_bench_cloud_io cloud_io_bench.cpp)
target_link_libraries(wltcl_bench_cloud_io PRIVATE wltcl::core benchmark::benchmark wltcl::warnings)

add_executable(wltcl_bench_locator locator_bench.cpp heap_counter.cpp)
target_link_libraries(wltcl_bench_locator PRIVATE wltcl::core benchmark::benchmark wltcl::warnings)

add_executable(wltcl_bench_calibration calibration_bench.cpp)
target_link_libraries(wltcl_bench_calibration PRIVATE wltcl::core benchmark::benchmark wltcl::warnings)

add_executable(wltcl_bench_lidar lidar_bench.cpp)
target_link_libraries(wltcl_bench_lidar PRIVATE wltcl::core wltcl::hardware benchmark::benchmark wltcl::warnings)

if(WLTCL_BUILD_GUI)
  add_executable(wltcl_bench_view view_bench.cpp)
  target_link_libraries(wltcl_bench_view PRIVATE wltcl::ui benchmark::benchmark wltcl::warnings)
endif()

# Not a Google Benchmark: many Locate-truck cycles with faults injected, memory reported (docs/benchmarks.md).
add_executable(wltcl_bench_soak soak_locate.cpp heap_counter.cpp)
target_link_libraries(wltcl_bench_soak PRIVATE wltcl::core wltcl::hardware wltcl::warnings)
