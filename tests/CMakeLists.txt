# Tests mirror the libraries. Labels: unit, integration, gui, render, slow.
set(WLTCL_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/realdata" CACHE PATH
    "Third-party test data (read only; tests skip when absent)")

# wltcl_add_gtest(<name> [QT_MAIN] LABELS <labels...> SOURCES <files...> LIBRARIES <targets...>)
# QT_MAIN: a main with a QCoreApplication, which Qt's sockets need.
function(wltcl_add_gtest name)
  cmake_parse_arguments(ARG "QT_MAIN" "" "LABELS;SOURCES;LIBRARIES" ${ARGN})
  if(ARG_QT_MAIN)
    add_executable(${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/tests/hardware/support/qt_gtest_main.cpp)
    target_link_libraries(${name} PRIVATE Qt6::Core)
    set(main GTest::gtest)
  else()
    add_executable(${name} ${ARG_SOURCES})
    set(main GTest::gtest_main)
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} GTest::gtest ${main} wltcl::warnings)
  target_compile_definitions(${name} PRIVATE
    WLTCL_SHARED_DATA_DIR="${WLTCL_SHARED_DATA_DIR}"
    WLTCL_BINARY_DIR="${PROJECT_BINARY_DIR}/bin"
    WLTCL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  list(GET ARG_LABELS 0 first_label)
  gtest_discover_tests(${name} PROPERTIES LABELS ${first_label} DISCOVERY_TIMEOUT 60)
  list(LENGTH ARG_LABELS label_count)
  if(label_count GREATER 1)
    # gtest_discover_tests flattens a list in PROPERTIES; set several labels after discovery,
    # from the list of test names it leaves in <target>_TESTS.
    set(labels_script "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
    file(WRITE "${labels_script}"
         "if(${name}_TESTS)
  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")
endif()
")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_script}")
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(hardware)
add_subdirectory(app)
if(WLTCL_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(packaging)
