# Tests mirror the libraries. Labels: unit, integration, gui, render, slow.
set(WLTCL_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/realdata" CACHE PATH
    "Third-party test data (read only; tests skip when absent)")

# wltcl_add_gtest(<name> LABELS <labels...> SOURCES <files...> LIBRARIES <targets...>)
function(wltcl_add_gtest name)
  cmake_parse_arguments(ARG "" "" "LABELS;SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} GTest::gtest GTest::gtest_main
                        wltcl::warnings)
  target_compile_definitions(${name} PRIVATE
    WLTCL_SHARED_DATA_DIR="${WLTCL_SHARED_DATA_DIR}"
    WLTCL_BINARY_DIR="${PROJECT_BINARY_DIR}/bin")
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(hardware)
add_subdirectory(app)
if(WLTCL_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(packaging)
