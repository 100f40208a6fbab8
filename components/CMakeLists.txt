# Each component is a node (its logic on Taut's samples, no DDS) and a thin DDS shell.
# The nodes, with the IDL <-> library conversions, form one library that `taut sim` also
# links, so a mission flown in one process runs the same code as one flown over DDS.
add_library(taut_polygon_msgs STATIC common/polygon_msgs.cpp common/contacts.cpp)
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

# The DDS shells, one per component (components/common/dds_binding.hpp): what each binary
# runs, and what tests/component/test_bindings.cpp drives beside the nodes.
add_library(taut_shells STATIC
  vehicle/vehicle_component.cpp sonar/sonar_component.cpp modeller/modeller_component.cpp
  planner/planner_component.cpp autopilot/autopilot_component.cpp)
add_library(taut::shells ALIAS taut_shells)
target_link_libraries(taut_shells PUBLIC taut::runtime taut::dds taut::nodes taut::scenario
  PRIVATE taut::warnings)

foreach(component vehicle sonar modeller planner autopilot)
  add_executable(taut-${component} ${component}/main.cpp)
  target_link_libraries(taut-${component} PRIVATE taut::shells taut::warnings)
endforeach()
