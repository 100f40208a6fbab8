# Clock with time warp (pure), signals, component lifecycle and the shared component main.
add_library(taut_clock STATIC clock.cpp)
add_library(taut::clock ALIAS taut_clock)
target_include_directories(taut_clock PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_clock PRIVATE taut::warnings)

add_library(taut_runtime STATIC signals.cpp component.cpp main.cpp data_path.cpp memory.cpp)
add_library(taut::runtime ALIAS taut_runtime)
target_include_directories(taut_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_runtime PUBLIC taut::clock taut::dds taut::config taut::util
  Threads::Threads PRIVATE taut::warnings)
target_compile_definitions(taut_runtime PRIVATE TAUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
