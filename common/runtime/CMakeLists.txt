# Signals, component lifecycle and the shared component main: DDS side. Its pure parts are
# common/clock and common/status.
add_library(taut_runtime STATIC signals.cpp component.cpp main.cpp)
add_library(taut::runtime ALIAS taut_runtime)
target_include_directories(taut_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_runtime PUBLIC taut::clock taut::status taut::dds taut::config taut::util
  Threads::Threads PRIVATE taut::security taut::warnings)
