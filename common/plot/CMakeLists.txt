# Line figures into PNG and SVG with Cairo (pure: Cairo only).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg)
add_library(taut_plot STATIC figure.cpp)
add_library(taut::plot ALIAS taut_plot)
target_include_directories(taut_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_plot PUBLIC PkgConfig::CAIRO PRIVATE taut::warnings)
