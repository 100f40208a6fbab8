# IDL <-> geometry conversions shared by the components that send or receive shapes.
add_library(taut_polygon_msgs STATIC common/polygon_msgs.cpp)
add_library(taut::polygon_msgs ALIAS taut_polygon_msgs)
target_include_directories(taut_polygon_msgs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_polygon_msgs PUBLIC taut::msgs taut::geometry PRIVATE taut::warnings)

add_executable(taut-planner planner/main.cpp planner/planner_component.cpp planner/conversions.cpp)
target_link_libraries(taut-planner PRIVATE taut::runtime taut::dds taut::planning taut::vehicle
  taut::polygon_msgs
  taut::warnings)

add_executable(taut-vehicle vehicle/main.cpp vehicle/vehicle_component.cpp vehicle/conversions.cpp)
target_link_libraries(taut-vehicle PRIVATE taut::runtime taut::dds taut::vehicle taut::warnings)

add_executable(taut-autopilot autopilot/main.cpp autopilot/autopilot_component.cpp
  autopilot/conversions.cpp)
target_link_libraries(taut-autopilot PRIVATE taut::runtime taut::dds taut::control taut::warnings)

add_executable(taut-sonar sonar/main.cpp sonar/sonar_component.cpp sonar/conversions.cpp)
target_link_libraries(taut-sonar PRIVATE taut::runtime taut::dds taut::sonar taut::scenario
  taut::warnings)

add_executable(taut-modeller modeller/main.cpp modeller/modeller_component.cpp
  modeller/conversions.cpp)
target_link_libraries(taut-modeller PRIVATE taut::runtime taut::dds taut::mapping taut::scenario
  taut::polygon_msgs
  taut::warnings)
