# The VRBVG planner: graph, travel-time A*, ties and hysteresis (pure: std + geometry).
add_library(taut_planning STATIC planner.cpp)
add_library(taut::planning ALIAS taut_planning)
target_include_directories(taut_planning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_planning PUBLIC taut::geometry PRIVATE taut::vehicle taut::warnings)
