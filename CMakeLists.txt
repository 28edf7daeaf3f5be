cmake_minimum_required(VERSION 3.22)
project(wltcl VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Truck compartment localisation with a rotating 2-D LiDAR")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

option(WLTCL_BUILD_TESTS "Build the test suite" ON)
option(WLTCL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(WLTCL_BUILD_GUI "Build the Qt6 user interface and the wltcl GUI" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(WltclWarnings)
include(WltclDependencies)
include(WltclFuzzer)

if(WLTCL_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

add_subdirectory(core)
add_subdirectory(hardware)
if(WLTCL_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(WLTCL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(WLTCL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(packaging)

find_program(CLANG_FORMAT_PROGRAM clang-format)
if(CLANG_FORMAT_PROGRAM)
  file(GLOB_RECURSE WLTCL_FORMAT_SOURCES CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/core/*.[ch]pp ${PROJECT_SOURCE_DIR}/core/*.h
       ${PROJECT_SOURCE_DIR}/hardware/*.[ch]pp ${PROJECT_SOURCE_DIR}/hardware/*.h
       ${PROJECT_SOURCE_DIR}/ui/*.[ch]pp ${PROJECT_SOURCE_DIR}/ui/*.h
       ${PROJECT_SOURCE_DIR}/app/*.[ch]pp ${PROJECT_SOURCE_DIR}/tests/*.[ch]pp
       ${PROJECT_SOURCE_DIR}/tests/*.h ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  add_custom_target(format COMMAND ${CLANG_FORMAT_PROGRAM} -i ${WLTCL_FORMAT_SOURCES}
                    COMMENT "clang-format on the project sources" VERBATIM)
  add_custom_target(format-check
                    COMMAND ${CLANG_FORMAT_PROGRAM} --dry-run --Werror ${WLTCL_FORMAT_SOURCES}
                    COMMENT "Checking the project sources against .clang-format" VERBATIM)
endif()
