# Installation (GNUInstallDirs), desktop integration and the Debian package:
#   cmake --install build --prefix /usr      or      (cd build && cpack -G DEB)
# The version in the metainfo and the man pages is project(VERSION), substituted here.
set(slamr_app_id org.slamr.workstation)
set(SLAMR_UDEV_RULES_DIR "lib/udev/rules.d" CACHE STRING "udev rules folder, relative to the install prefix")

configure_file(${slamr_app_id}.metainfo.xml ${CMAKE_CURRENT_BINARY_DIR}/${slamr_app_id}.metainfo.xml @ONLY)
configure_file(slamr.1 ${CMAKE_CURRENT_BINARY_DIR}/slamr.1 @ONLY)
configure_file(slamr-workstation.1 ${CMAKE_CURRENT_BINARY_DIR}/slamr-workstation.1 @ONLY)

if(TARGET slamr)
  install(TARGETS slamr RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/slamr.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
if(TARGET slamr-workstation)
  install(TARGETS slamr-workstation RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/slamr-workstation.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  install(FILES ${slamr_app_id}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${slamr_app_id}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES ${slamr_app_id}.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()

# Stable names and dialout access for the laser and USB-serial adapters (docs/devices.md, "udev rules").
install(FILES 60-slamr-devices.rules DESTINATION ${SLAMR_UDEV_RULES_DIR})

# The validators run when installed (desktop-file-utils, appstream) and skip with a message otherwise.
foreach(check "desktop|desktop-file-validate|${CMAKE_CURRENT_SOURCE_DIR}/${slamr_app_id}.desktop"
              "appstream|appstreamcli|${CMAKE_CURRENT_BINARY_DIR}/${slamr_app_id}.metainfo.xml")
  string(REPLACE "|" ";" check "${check}")
  list(GET check 0 name)
  list(GET check 1 tool)
  list(GET check 2 file)
  add_test(NAME packaging_${name}_validate COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate.sh ${tool} ${file})
  set_tests_properties(packaging_${name}_validate PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
add_test(NAME packaging_man_pages
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate.sh groff
                 ${CMAKE_CURRENT_BINARY_DIR}/slamr.1 ${CMAKE_CURRENT_BINARY_DIR}/slamr-workstation.1)
set_tests_properties(packaging_man_pages PROPERTIES SKIP_RETURN_CODE 77)

# The Debian package: Depends come from the binaries' shared libraries (dpkg-shlibdeps), plus what is loaded at
# run time and so is invisible to it (the SVG icon engine for the window icon).
set(CPACK_PACKAGE_NAME slamr-workstation)
set(CPACK_PACKAGE_VENDOR "SLAM-R Workstation")
set(CPACK_PACKAGE_CONTACT "SLAM-R Workstation maintainers <slamr@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "mapping workstation for mobile robots (tinySLAM + RFID landmarks)")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6svg6")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "udev")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "An operator drives a Pioneer robot and watches an occupancy-grid map grow live from a Hokuyo URG-04LX laser,\n with RFID-tagged objects appearing on the map by name. Includes the slamr command line.")
include(CPack)
