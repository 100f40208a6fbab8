# Clock with time warp (pure), signals, component lifecycle and the shared component main.
add_library(taut_clock STATIC clock.cpp)
add_library(taut::clock ALIAS taut_clock)
target_include_directories(taut_clock PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_clock PRIVATE taut::warnings)

# The pure part (no DDS), for component nodes and `taut sim`: what a component's logic
# reports (mode, counters, errors, notes), memory locking.
add_library(taut_status STATIC status.cpp memory.cpp)
add_library(taut::status ALIAS taut_status)
target_include_directories(taut_status PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_status PUBLIC taut::util Threads::Threads PRIVATE taut::warnings)

add_library(taut_runtime STATIC signals.cpp component.cpp main.cpp)
add_library(taut::runtime ALIAS taut_runtime)
target_include_directories(taut_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_runtime PUBLIC taut::clock taut::status taut::dds taut::config taut::util
  Threads::Threads PRIVATE taut::security taut::warnings)
