# The VRBVG planner: free space, the corner graph kept across cycles, travel-time A*, path
# shaping, escape, wall following, ties and hysteresis (pure: std + geometry).
add_library(taut_planning STATIC free_space.cpp corner_graph.cpp search.cpp shaping.cpp turns.cpp
  escape.cpp wall_following.cpp clearance_guard.cpp moving.cpp evade.cpp planner.cpp)
add_library(taut::planning ALIAS taut_planning)
target_include_directories(taut_planning PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/taut>)
target_link_libraries(taut_planning PUBLIC taut::geometry PRIVATE taut::vehicle taut::warnings)
