# Debian's VTK Qt module and PCL's config drag Qt5 in; no built binary may load it.
add_test(NAME wltcl_binaries_load_only_qt6
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_qt6_only.sh ${PROJECT_BINARY_DIR}/bin)
set_tests_properties(wltcl_binaries_load_only_qt6 PROPERTIES LABELS integration)

add_test(NAME wltcl_deb_package_installs_and_runs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_deb_package.sh ${PROJECT_BINARY_DIR})
set_tests_properties(wltcl_deb_package_installs_and_runs PROPERTIES LABELS "integration;slow" TIMEOUT 600)
