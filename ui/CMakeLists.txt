# wltcl_ui: Qt6 Widgets and the VTK 3-D view through our own Qt6 bridge widget.
# Never link VTK::GUISupportQt: Debian 12 builds it for Qt5 (../shared/docs/qt6-vtk.md).
set(CMAKE_AUTOMOC ON)
add_library(wltcl_ui
  include/wltcl/ui/view/vtk_bridge_widget.h
  include/wltcl/ui/view/cloud_view.h
  include/wltcl/ui/window/main_window.h
  include/wltcl/ui/window/result_dock.h
  include/wltcl/ui/jobs/qt_progress.h
  src/view/vtk_bridge_widget.cpp
  src/view/cloud_actor.cpp
  include/wltcl/ui/view/cloud_colouring.h
  src/view/cloud_colouring.cpp
  src/view/result_actors.cpp
  src/view/cloud_view.cpp
  src/window/result_dock.cpp
  src/window/main_window.cpp
  src/window/language.cpp
  src/history/run_history.cpp
  src/history/history_dock.cpp
  src/history/scan_archive.cpp
  src/window/single_instance.cpp
  include/wltcl/ui/window/script_runner.h
  src/window/script_runner.cpp
  include/wltcl/ui/history/history_dock.h
  include/wltcl/ui/history/scan_archive.h
  include/wltcl/ui/window/single_instance.h
  include/wltcl/ui/window/device_status_dock.h
  src/window/device_status_dock.cpp
  include/wltcl/ui/window/device_session.h
  src/window/device_session.cpp
  src/window/main_window_devices.cpp
  include/wltcl/ui/window/app_settings.h
  src/window/app_settings.cpp
  include/wltcl/ui/window/settings_dialog.h
  src/window/settings_dialog.cpp
  include/wltcl/ui/window/intensity_histogram.h
  src/window/intensity_histogram.cpp
  include/wltcl/ui/window/site_setup_dialog.h
  src/window/site_setup_dialog.cpp
  include/wltcl/ui/window/calibration_wizard.h
  src/window/calibration_wizard.cpp
  include/wltcl/ui/window/log_dock.h
  src/window/log_dock.cpp
  include/wltcl/ui/window/guarded_application.h
  src/window/guarded_application.cpp
)
add_library(wltcl::ui ALIAS wltcl_ui)
target_include_directories(wltcl_ui PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(wltcl_ui
  PUBLIC wltcl::core wltcl::hardware Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent Qt6::Sql
         ${WLTCL_VTK_TARGETS}
  PRIVATE wltcl::warnings)
# Qt's "#warning ... not compatible with GLEW" is expected in the bridge (see the file's header).
set_source_files_properties(src/view/vtk_bridge_widget.cpp PROPERTIES COMPILE_OPTIONS -Wno-cpp)
# VTK object factories (OpenGL renderer, interaction styles) register in the translation units
# that create VTK objects, which live here; without this vtkRenderer::New() renders nothing.
vtk_module_autoinit(TARGETS wltcl_ui MODULES ${WLTCL_VTK_TARGETS})

# English source strings; translations/wltcl_<locale>.ts compiled to .qm and embedded.
qt_add_translations(wltcl_ui TS_FILES ${PROJECT_SOURCE_DIR}/translations/wltcl_zh_CN.ts RESOURCE_PREFIX /i18n)
