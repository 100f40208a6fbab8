# Scenario files: true obstacles, start and goal, validated on load.
add_library(taut_scenario STATIC scenario.cpp mission.cpp random_field.cpp judge.cpp)
add_library(taut::scenario ALIAS taut_scenario)
target_include_directories(taut_scenario PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/taut>)
target_link_libraries(taut_scenario PUBLIC taut::geometry taut::vehicle PRIVATE taut::config taut::util taut::warnings)
