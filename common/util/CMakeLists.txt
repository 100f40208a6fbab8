# Small pure helpers: statistics, JSON text, string distance. std only.
add_library(taut_util STATIC args.cpp stats.cpp json.cpp text.cpp)
add_library(taut::util ALIAS taut_util)
target_include_directories(taut_util PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_util PRIVATE taut::warnings)
