# Each component is a node (its logic on Taut's samples, no DDS) and a thin DDS shell.
# The nodes, with the IDL <-> library conversions, form one library that `taut sim` also
# links, so a mission flown in one process runs the same code as one flown over DDS.
add_library(taut_polygon_msgs STATIC common/polygon_msgs.cpp)
add_library(taut::polygon_msgs ALIAS taut_polygon_msgs)
target_include_directories(taut_polygon_msgs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_polygon_msgs PUBLIC taut::msgs taut::geometry PRIVATE taut::warnings)

add_library(taut_nodes STATIC
  vehicle/vehicle_node.cpp vehicle/conversions.cpp vehicle/checkpoint.cpp
  sonar/sonar_node.cpp sonar/conversions.cpp
  modeller/modeller_node.cpp modeller/conversions.cpp
  planner/planner_node.cpp planner/conversions.cpp
  autopilot/autopilot_node.cpp autopilot/conversions.cpp)
add_library(taut::nodes ALIAS taut_nodes)
target_include_directories(taut_nodes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_nodes PUBLIC taut::msgs taut::status taut::vehicle taut::control
  taut::sonar taut::mapping taut::planning taut::scenario taut::polygon_msgs PRIVATE taut::warnings)

add_executable(taut-planner planner/main.cpp planner/planner_component.cpp)
target_link_libraries(taut-planner PRIVATE taut::runtime taut::dds taut::nodes taut::warnings)

add_executable(taut-vehicle vehicle/main.cpp vehicle/vehicle_component.cpp)
target_link_libraries(taut-vehicle PRIVATE taut::runtime taut::dds taut::nodes taut::scenario taut::warnings)

add_executable(taut-autopilot autopilot/main.cpp autopilot/autopilot_component.cpp)
target_link_libraries(taut-autopilot PRIVATE taut::runtime taut::dds taut::nodes taut::warnings)

add_executable(taut-sonar sonar/main.cpp sonar/sonar_component.cpp)
target_link_libraries(taut-sonar PRIVATE taut::runtime taut::dds taut::nodes taut::scenario
  taut::warnings)

add_executable(taut-modeller modeller/main.cpp modeller/modeller_component.cpp)
target_link_libraries(taut-modeller PRIVATE taut::runtime taut::dds taut::nodes taut::scenario
  taut::warnings)
