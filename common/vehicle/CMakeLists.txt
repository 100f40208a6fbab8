# REMUS 100 horizontal-plane model and ocean current (pure: std only).
add_library(taut_vehicle STATIC remus_model.cpp)
add_library(taut::vehicle ALIAS taut_vehicle)
target_include_directories(taut_vehicle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_vehicle PRIVATE taut::warnings)
