# yaml-cpp -> plain Params structs with validation. No DDS.
add_library(taut_config STATIC config.cpp)
add_library(taut::config ALIAS taut_config)
target_include_directories(taut_config PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/taut>)
target_link_libraries(taut_config PUBLIC yaml-cpp taut::util PRIVATE taut::warnings)
