# CPACK_PRE_BUILD_SCRIPTS: after cpack installed a package's files and before it packs them,
# the static libraries of taut-dev lose their debug sections (the programs' debug files are in
# taut-dbgsym; a static library's would only make taut-dev ten times larger).
file(GLOB_RECURSE libraries "${CPACK_TEMPORARY_INSTALL_DIRECTORY}/*.a")
foreach(lib IN LISTS libraries)
  execute_process(COMMAND strip --strip-debug "${lib}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "strip --strip-debug ${lib} failed (${rc})")
  endif()
endforeach()
