# Heading and speed control with current compensation (eq. 7) and the fail-safe modes
# (pure: std only).
add_library(taut_control STATIC heading_controller.cpp speed_controller.cpp autopilot.cpp)
add_library(taut::control ALIAS taut_control)
target_include_directories(taut_control PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/taut>)
target_link_libraries(taut_control PUBLIC taut::vehicle PRIVATE taut::warnings)
