# What a component's logic reports (mode, counters, errors, notes), its cycle schedule and
# memory locking: the pure part of the runtime, for component nodes and `taut sim`.
add_library(taut_status STATIC status.cpp memory.cpp)
add_library(taut::status ALIAS taut_status)
target_include_directories(taut_status PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_status PUBLIC taut::util Threads::Threads PRIVATE taut::warnings)
