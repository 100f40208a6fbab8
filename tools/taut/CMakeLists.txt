# The `taut` command line: monitoring tools (topic list|echo|hz, health) and one-shot
# planning (plan, goal); running systems (launch, run) and their recordings (plot, export, replay).
add_executable(taut main.cpp topic_commands.cpp health_command.cpp plan_command.cpp goal_command.cpp
  contact_command.cpp
  launch_command.cpp run_command.cpp recording_commands.cpp scenario_command.cpp
  soak_command.cpp sim_command.cpp security_command.cpp bridge_command.cpp)
target_include_directories(taut PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(taut PRIVATE taut::runtime taut::dds taut::util taut::planning
  taut::scenario taut::config taut::launch taut::recording
  taut::plot taut::geometry taut::nodes taut::analysis taut::harness taut::summaries
  taut::security taut::bridge taut::warnings)
