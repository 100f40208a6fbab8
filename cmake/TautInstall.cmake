# Install and package: `cmake --install build --prefix P` puts
#   P/bin                     taut and the five components
#   P/include/taut/msg, idl   the generated types and their IDL
#   P/include/taut/common/..  the pure libraries' headers
#   P/lib/.../libtaut_*.a     those libraries, and lib/.../cmake/taut: find_package(taut) gives
#                             taut::msgs, taut::geometry, taut::planning, taut::vehicle,
#                             taut::control, taut::mapping, taut::sonar, taut::scenario
#   P/share/taut              the QoS file, configs, systems, scenarios, missions (deploy/)
#   P/lib/systemd/system      taut@.service
#   P/share/doc/taut          copyright, changelog.Debian.gz
# and `cpack` (tools/package) builds the Debian packages of the same tree under /usr: taut
# (the programs, share/taut, the unit, the docs: the "runtime" component), taut-dev (headers,
# static libraries, the CMake package: "dev") and taut-dbgsym (the programs' debug files).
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
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(TARGETS taut taut-vehicle taut-sonar taut-modeller taut-planner taut-autopilot
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

install(DIRECTORY ${CMAKE_BINARY_DIR}/generated/taut/msg/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/taut/msg COMPONENT dev FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/idl/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/taut/idl COMPONENT dev FILES_MATCHING PATTERN "*.idl")
foreach(lib IN LISTS TAUT_EXPORTED)
  if(NOT lib STREQUAL "msgs")
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/common/${lib}/
      DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/taut/common/${lib} COMPONENT dev
      FILES_MATCHING PATTERN "*.hpp")
  endif()
endforeach()

# share/taut beside bin/ is where the binaries look for their data (common/util/data_path.hpp).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/ DESTINATION ${CMAKE_INSTALL_DATADIR}/taut
  COMPONENT runtime PATTERN systemd EXCLUDE PATTERN debian EXCLUDE)
# What Debian puts in every package's doc folder: the licence (machine-readable) and the
# changelog (changelog.gz: a version without a Debian revision makes a native package).
foreach(component runtime dev)
  set(doc_name taut)
  if(component STREQUAL "dev")
    set(doc_name taut-dev)
  endif()
  install(FILES ${PROJECT_SOURCE_DIR}/deploy/debian/copyright
    DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${doc_name} COMPONENT ${component})
  install(CODE "
    set(doc \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/doc/${doc_name}\")
    file(MAKE_DIRECTORY \${doc})
    execute_process(COMMAND gzip -9 -n -c ${PROJECT_SOURCE_DIR}/deploy/debian/changelog
      OUTPUT_FILE \${doc}/changelog.gz COMMAND_ERROR_IS_FATAL ANY)
  " COMPONENT ${component})
endforeach()
# The unit names the binary where it is installed: written at install time, for the prefix
# given then (cpack installs for /usr).
install(CODE "
  set(bindir \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  set(datadir \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}\")
  set(unit \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/systemd/system/taut@.service\")
  message(STATUS \"Installing: \${unit}\")
  configure_file(${PROJECT_SOURCE_DIR}/deploy/systemd/taut@.service.in \${unit} @ONLY)
" COMPONENT runtime)

install(EXPORT tautTargets NAMESPACE taut:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/taut
  COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tautConfig.cmake.in
  ${CMAKE_BINARY_DIR}/tautConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/taut
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/tautConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/tautConfig.cmake ${CMAKE_BINARY_DIR}/tautConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/taut COMPONENT dev)

# The Debian packages, one per component. taut's Depends come from its binaries' shared
# libraries (dpkg-shlibdeps), plus the discovery server, which `taut launch` runs in server
# mode; taut-dev's are what tautConfig.cmake finds. The binaries are stripped into taut-dbgsym
# (a .ddeb, by build id under /usr/lib/debug/.build-id; CPackDeb strips what it splits, so
# CPACK_STRIP_FILES stays off); tools/package builds them with -g. The static libraries lose
# their debug sections (strip_static_libraries.cmake).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME taut)
set(CPACK_PACKAGE_VENDOR "Taut")
set(CPACK_PACKAGE_CONTACT "Taut maintainers <maintainers@taut.invalid>")
# No CPACK_PACKAGE_DESCRIPTION_SUMMARY: CPackDeb would put it before each package's own
# description, whose first line is that package's synopsis.
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PRE_BUILD_SCRIPTS ${PROJECT_SOURCE_DIR}/cmake/strip_static_libraries.cmake)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://taut.invalid/")

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME taut)
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION
  "real-time path planning for torpedo-type AUVs in unknown water
The sonar emulator, obstacle modeller, VRBVG planner, autopilot and REMUS
vehicle simulator as separate Fast DDS processes, the taut command line,
the shipped configurations, scenarios and missions, and a systemd unit.")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "fastdds-tools")
set(CPACK_DEBIAN_RUNTIME_DEBUGINFO_PACKAGE ON)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_EXTRA
  ${PROJECT_SOURCE_DIR}/deploy/debian/postinst ${PROJECT_SOURCE_DIR}/deploy/debian/postrm)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_STRICT_PERMISSION ON)

set(CPACK_DEBIAN_DEV_PACKAGE_NAME taut-dev)
set(CPACK_DEBIAN_DEV_DESCRIPTION
  "real-time path planning for torpedo-type AUVs: development files
The generated DDS types, their IDL, the headers and static libraries of
Taut's pure libraries (geometry, planning, vehicle, control, mapping, sonar,
scenario) and their CMake package: find_package(taut).")
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
  "taut (= ${PROJECT_VERSION}), libfastrtps-dev, libfastcdr-dev, libyaml-cpp-dev, libboost-dev")
include(CPack)
