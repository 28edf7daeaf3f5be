set(CMAKE_AUTOMOC ON)

# wltcl_add_qttest(<name> LABELS <labels...> PLATFORM <offscreen|xcb> SOURCES <files...>)
function(wltcl_add_qttest name)
  cmake_parse_arguments(ARG "" "PLATFORM" "LABELS;SOURCES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE wltcl::ui Qt6::Test wltcl::warnings)
  add_test(NAME ${name} COMMAND ${name})
  set(environment "QT_QPA_PLATFORM=${ARG_PLATFORM}")
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" ENVIRONMENT "${environment}"
                       TIMEOUT 300)
endfunction()

wltcl_add_qttest(wltcl_ui_main_window_test LABELS gui PLATFORM offscreen
  SOURCES window/main_window_test.cpp)
wltcl_add_qttest(wltcl_ui_cloud_view_render_test LABELS render PLATFORM xcb
  SOURCES view/cloud_view_render_test.cpp)
wltcl_add_qttest(wltcl_ui_history_test LABELS gui PLATFORM offscreen
  SOURCES window/history_test.cpp)
target_link_libraries(wltcl_ui_history_test PRIVATE Qt6::Sql)
wltcl_add_qttest(wltcl_ui_single_instance_test LABELS gui PLATFORM offscreen
  SOURCES window/single_instance_test.cpp)
wltcl_add_qttest(wltcl_ui_translation_test LABELS gui PLATFORM offscreen
  SOURCES window/translation_test.cpp)
target_compile_definitions(wltcl_ui_translation_test PRIVATE WLTCL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
wltcl_add_qttest(wltcl_ui_script_test LABELS gui PLATFORM offscreen
  SOURCES window/script_test.cpp)
target_compile_definitions(wltcl_ui_script_test PRIVATE WLTCL_BINARY_DIR="${PROJECT_BINARY_DIR}/bin")
add_dependencies(wltcl_ui_script_test wltcl)
wltcl_add_qttest(wltcl_ui_guarded_application_test LABELS gui PLATFORM offscreen
  SOURCES window/guarded_application_test.cpp)
wltcl_add_qttest(wltcl_ui_termination_test LABELS gui integration PLATFORM offscreen
  SOURCES window/termination_test.cpp)
target_compile_definitions(wltcl_ui_termination_test PRIVATE WLTCL_BINARY_DIR="${PROJECT_BINARY_DIR}/bin")
add_dependencies(wltcl_ui_termination_test wltcl wltcl-sim wltcl-cli)
wltcl_add_qttest(wltcl_ui_locate_test LABELS gui PLATFORM offscreen
  SOURCES window/locate_test.cpp)
# The same operator path with the real 3-D view under Xvfb: the key points must be drawn.
add_test(NAME wltcl_ui_locate_render_test COMMAND wltcl_ui_locate_test)
set_tests_properties(wltcl_ui_locate_render_test PROPERTIES LABELS render ENVIRONMENT "QT_QPA_PLATFORM=xcb"
                     TIMEOUT 300)
wltcl_add_qttest(wltcl_ui_device_status_test LABELS gui integration PLATFORM offscreen
  SOURCES window/device_status_test.cpp)
wltcl_add_qttest(wltcl_ui_device_scan_test LABELS gui integration slow PLATFORM offscreen
  SOURCES window/device_scan_test.cpp)
wltcl_add_qttest(wltcl_ui_settings_test LABELS gui integration PLATFORM offscreen
  SOURCES window/settings_test.cpp)
target_link_libraries(wltcl_ui_settings_test PRIVATE PkgConfig::MODBUS)
wltcl_add_qttest(wltcl_ui_site_setup_test LABELS render PLATFORM xcb
  SOURCES view/site_setup_test.cpp)
wltcl_add_qttest(wltcl_ui_calibration_wizard_test LABELS gui PLATFORM offscreen
  SOURCES window/calibration_wizard_test.cpp)
wltcl_add_qttest(wltcl_ui_log_test LABELS gui PLATFORM offscreen
  SOURCES window/log_test.cpp)
