# The only hand-written code that includes Fast DDS: participant, typed readers and writers,
# QoS profiles, deadline and liveliness accounting, message reflection.
add_library(taut_dds STATIC participant.cpp endpoints.cpp)
add_library(taut::dds ALIAS taut_dds)
target_include_directories(taut_dds PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_dds PUBLIC taut::msgs taut::util taut::cdr fastrtps PRIVATE taut::security
  taut::warnings)
