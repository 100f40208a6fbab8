# Forward-looking imaging sonar emulator (pure: std + geometry).
add_library(taut_sonar STATIC sonar.cpp)
add_library(taut::sonar ALIAS taut_sonar)
target_include_directories(taut_sonar PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/taut>)
target_link_libraries(taut_sonar PUBLIC taut::geometry PRIVATE taut::warnings)
