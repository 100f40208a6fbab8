# Run recordings in SQLite, and the MCAP writer (pure: no DDS; payloads are opaque CDR bytes).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
add_library(taut_recording STATIC run_db.cpp mcap.cpp mcap_export.cpp mcap_reader.cpp)
add_library(taut::recording ALIAS taut_recording)
target_include_directories(taut_recording PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_recording PUBLIC PkgConfig::SQLITE3 PRIVATE taut::warnings)

# The IDL texts, embedded for the MCAP schemas (idl_schemas.cpp): regenerated when an IDL
# file changes (CMAKE_CONFIGURE_DEPENDS).
file(GLOB taut_idl_files ${PROJECT_SOURCE_DIR}/idl/*.idl)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${taut_idl_files})
set(inc "constexpr IdlFile kIdlFiles[] = {\n")
foreach(f IN LISTS taut_idl_files)
  get_filename_component(name ${f} NAME)
  file(READ ${f} text)
  string(APPEND inc "    {\"${name}\", R\"taut_idl(${text})taut_idl\"},\n")
endforeach()
string(APPEND inc "};\n")
# Written through a copy, so an unchanged text does not rebuild (no @VAR@ substitution).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/idl_texts.inc.new "${inc}")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/idl_texts.inc.new ${CMAKE_CURRENT_BINARY_DIR}/idl_texts.inc
  COPYONLY)
target_sources(taut_recording PRIVATE idl_schemas.cpp)
target_include_directories(taut_recording PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
