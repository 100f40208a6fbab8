# Install and package: `cmake --install build --prefix P` puts
#   P/bin                     taut and the five components
#   P/include/taut/msg, idl   the generated types and their IDL
#   P/include/taut/common/..  the pure libraries' headers
#   P/lib/.../libtaut_*.a     those libraries, and lib/.../cmake/taut: find_package(taut) gives
#                             taut::msgs, taut::geometry, taut::planning, taut::vehicle,
#                             taut::control, taut::mapping, taut::sonar, taut::scenario
#   P/share/taut              the QoS file, configs, systems, scenarios, missions (deploy/)
#   P/lib/systemd/system      taut@.service
# and `cpack` (tools/package) builds the Debian package of the same tree under /usr.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The libraries a downstream project links, and those they link.
set(TAUT_EXPORTED msgs util config geometry vehicle control mapping sonar scenario planning)
set(exported_targets taut_warnings)
foreach(lib IN LISTS TAUT_EXPORTED)
  set_target_properties(taut_${lib} PROPERTIES EXPORT_NAME ${lib})
  list(APPEND exported_targets taut_${lib})
endforeach()
set_target_properties(taut_warnings PROPERTIES EXPORT_NAME warnings)
install(TARGETS ${exported_targets} EXPORT tautTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS taut taut-vehicle taut-sonar taut-modeller taut-planner taut-autopilot
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(DIRECTORY ${CMAKE_BINARY_DIR}/generated/taut/msg/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/taut/msg FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/idl/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/taut/idl FILES_MATCHING PATTERN "*.idl")
foreach(lib IN LISTS TAUT_EXPORTED)
  if(NOT lib STREQUAL "msgs")
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/common/${lib}/
      DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/taut/common/${lib} FILES_MATCHING PATTERN "*.hpp")
  endif()
endforeach()

# share/taut beside bin/ is where the binaries look for their data (common/util/data_path.hpp).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/ DESTINATION ${CMAKE_INSTALL_DATADIR}/taut
  PATTERN systemd EXCLUDE)
# The unit names the binary where it is installed: written at install time, for the prefix
# given then (cpack installs for /usr).
install(CODE "
  set(bindir \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  set(datadir \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}\")
  set(unit \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/systemd/system/taut@.service\")
  message(STATUS \"Installing: \${unit}\")
  configure_file(${PROJECT_SOURCE_DIR}/deploy/systemd/taut@.service.in \${unit} @ONLY)
")

install(EXPORT tautTargets NAMESPACE taut:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/taut)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tautConfig.cmake.in
  ${CMAKE_BINARY_DIR}/tautConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/taut
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/tautConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/tautConfig.cmake ${CMAKE_BINARY_DIR}/tautConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/taut)

# The Debian package: Depends from the binaries' shared libraries (dpkg-shlibdeps), plus the
# discovery server, which `taut launch` runs in server mode.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME taut)
set(CPACK_PACKAGE_VENDOR "Taut")
set(CPACK_PACKAGE_CONTACT "Taut maintainers <maintainers@taut.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "real-time path planning for torpedo-type AUVs in unknown water (Fast DDS components)")
set(CPACK_PACKAGE_DESCRIPTION
  "Sonar emulator, obstacle modeller, VRBVG planner, autopilot and REMUS vehicle simulator as
separate Fast DDS processes, the taut command line, the IDL types and the pure libraries.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fastdds-tools")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libfastrtps-dev, libboost-dev, libyaml-cpp-dev")
include(CPack)
