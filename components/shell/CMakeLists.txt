add_library(taut_component_shell STATIC interface_shell.cpp)
add_library(taut::component_shell ALIAS taut_component_shell)
target_include_directories(taut_component_shell PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_component_shell PUBLIC taut::runtime PRIVATE taut::warnings)
