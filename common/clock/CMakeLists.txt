# The clock with time warp (pure).
add_library(taut_clock STATIC clock.cpp)
add_library(taut::clock ALIAS taut_clock)
target_include_directories(taut_clock PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_clock PRIVATE taut::warnings)
