# What a run's samples say, computed from their stamps alone: pure (std only), so a summary
# of a recording and of a simulation is the same code, and tests reach it without DDS. The
# host stall monitor (stall_monitor.hpp) is here too.
add_library(taut_analysis STATIC chain_latency.cpp)
add_library(taut::analysis ALIAS taut_analysis)
target_include_directories(taut_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_analysis PUBLIC taut::util PRIVATE taut::warnings)
