# Finds every third-party package in the order ../shared/docs/qt6-vtk.md prescribes:
# Qt6 first, then VTK with an explicit non-Qt module list, then PCL, whose imported targets are
# cleaned of the Qt5-based VTK::GUISupportQt it drags in.

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Ceres REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MODBUS REQUIRED IMPORTED_TARGET libmodbus>=3.1)
find_package(embree 3 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(ZLIB REQUIRED)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Network)
if(WLTCL_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets OpenGL OpenGLWidgets Sql Concurrent
               LinguistTools)
  if(WLTCL_BUILD_TESTS)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
  endif()

  set(WLTCL_VTK_COMPONENTS
      CommonCore CommonDataModel CommonColor CommonTransforms
      FiltersCore FiltersSources FiltersGeneral
      RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
      InteractionStyle InteractionWidgets IOImage)
  find_package(VTK 9.1 REQUIRED COMPONENTS ${WLTCL_VTK_COMPONENTS})
  # Kept apart: find_package(PCL) below overwrites VTK_LIBRARIES with a list holding GUISupportQt.
  list(TRANSFORM WLTCL_VTK_COMPONENTS PREPEND "VTK::" OUTPUT_VARIABLE WLTCL_VTK_TARGETS)
endif()

find_package(PCL 1.12 REQUIRED COMPONENTS common kdtree search filters sample_consensus
             segmentation features io surface)

# Strip the Qt5 VTK module from every PCL imported target, so no Qt5 library reaches a binary.
get_directory_property(wltcl_imported_targets IMPORTED_TARGETS)
foreach(wltcl_target IN LISTS wltcl_imported_targets)
  if(wltcl_target MATCHES "^pcl_")
    get_target_property(wltcl_links ${wltcl_target} INTERFACE_LINK_LIBRARIES)
    if(wltcl_links)
      list(REMOVE_ITEM wltcl_links VTK::GUISupportQt VTK::RenderingQt VTK::ViewsQt)
      set_target_properties(${wltcl_target} PROPERTIES INTERFACE_LINK_LIBRARIES "${wltcl_links}")
    endif()
  endif()
endforeach()

if(WLTCL_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(WLTCL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
