# Obstacle modelling from sonar images, C-obstacles, known area, and evaluation against the
# truth (pure: std + geometry).
add_library(taut_mapping STATIC modeller.cpp detection.cpp evidence_grid.cpp outline.cpp
  known_area.cpp pose_history.cpp c_obstacles.cpp map_eval.cpp tracker.cpp)
add_library(taut::mapping ALIAS taut_mapping)
target_include_directories(taut_mapping PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/taut>)
target_link_libraries(taut_mapping PUBLIC taut::geometry PRIVATE taut::warnings)
