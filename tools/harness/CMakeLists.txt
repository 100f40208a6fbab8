# The mission harness: a mission's component configs, its MissionGoal and how it ended (one
# judge for both runners); `taut sim` (the five nodes in one process on one sim clock) and its
# batches; `taut run` and `taut soak`'s live system (launch, record, watch); the soak's legs.
# Above the components (it runs their nodes), below the command line.
add_library(taut_harness STATIC mission_setup.cpp simulation.cpp batch.cpp live_system.cpp
  soak.cpp)
add_library(taut::harness ALIAS taut_harness)
target_include_directories(taut_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_harness PUBLIC taut::summaries taut::nodes taut::runtime taut::dds
  taut::launch taut::recording taut::scenario taut::config taut::planning taut::plot
  yaml-cpp PRIVATE taut::security taut::warnings)
