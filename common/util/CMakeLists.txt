# Small pure helpers: statistics, JSON text, string distance, data file lookup. std only.
add_library(taut_util STATIC args.cpp stats.cpp json.cpp text.cpp data_path.cpp)
add_library(taut::util ALIAS taut_util)
target_include_directories(taut_util PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/taut>)
target_link_libraries(taut_util PRIVATE taut::warnings)
