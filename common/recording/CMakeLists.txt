# Run recordings in SQLite, and the MCAP writer (pure: no DDS; payloads are opaque CDR bytes).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
add_library(taut_recording STATIC run_db.cpp mcap.cpp mcap_export.cpp mcap_reader.cpp)
add_library(taut::recording ALIAS taut_recording)
target_include_directories(taut_recording PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_recording PUBLIC PkgConfig::SQLITE3 taut::cdr PRIVATE taut::warnings)

# The IDL texts, embedded for the MCAP schemas (idl_schemas.cpp).
file(GLOB taut_idl_files ${PROJECT_SOURCE_DIR}/idl/*.idl)
target_sources(taut_recording PRIVATE idl_schemas.cpp)
taut_embed_texts(taut_recording idl_texts.inc "" ${taut_idl_files})
