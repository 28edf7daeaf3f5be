# Desktop integration and CPack: `cpack -G DEB` in the build folder makes a Debian package with
# its shared-library dependencies worked out by dpkg-shlibdeps.
install(FILES linux/wltcl.desktop DESTINATION share/applications)
install(FILES linux/org.wltcl.wltcl.metainfo.xml DESTINATION share/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/wltcl.svg DESTINATION share/icons/hicolor/scalable/apps)

set(CPACK_PACKAGE_NAME wltcl)
set(CPACK_PACKAGE_VENDOR "WLTCL")
set(CPACK_PACKAGE_CONTACT "WLTCL team <wltcl@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
include(CPack)
