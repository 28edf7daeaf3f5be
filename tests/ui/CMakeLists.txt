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
