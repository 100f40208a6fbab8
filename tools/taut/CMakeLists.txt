# The `taut` command line: monitoring tools (topic list|echo|hz, health) for now;
# launch, run, sim and plot come with the system issues.
add_executable(taut main.cpp topic_commands.cpp health_command.cpp)
target_include_directories(taut PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(taut PRIVATE taut::runtime taut::dds taut::util taut::warnings)
