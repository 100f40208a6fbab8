# REMUS 100 horizontal-plane model, ocean current and the velocity triangle (pure: std only).
add_library(taut_vehicle STATIC remus_model.cpp current_model.cpp velocity_triangle.cpp
  navigation.cpp)
add_library(taut::vehicle ALIAS taut_vehicle)
target_include_directories(taut_vehicle PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/taut>)
target_link_libraries(taut_vehicle PRIVATE taut::warnings)
