# Process supervision, system descriptions and shared-memory cleanup for `taut launch` and
# `taut run` (pure: config + POSIX, no DDS).
add_library(taut_launch STATIC supervisor.cpp system.cpp shm.cpp capture.cpp notify.cpp)
add_library(taut::launch ALIAS taut_launch)
target_include_directories(taut_launch PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_launch PUBLIC taut::config taut::util Threads::Threads
  PRIVATE taut::warnings)
