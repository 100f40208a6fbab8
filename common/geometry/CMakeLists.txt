# Planar geometry on Boost.Geometry: polygons, growth by d_c, union, simplification.
find_package(Boost 1.74 REQUIRED)
add_library(taut_geometry STATIC geometry.cpp)
add_library(taut::geometry ALIAS taut_geometry)
target_include_directories(taut_geometry PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/taut>)
target_link_libraries(taut_geometry PUBLIC Boost::headers PRIVATE taut::warnings)
# GCC 12 reports maybe-uninitialized inside Boost.Geometry's buffer join code once it is
# inlined into our translation units (a false positive in /usr/include); every user of this
# library instantiates those templates, so the suppression is public.
target_compile_options(taut_geometry PUBLIC $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
# Boost 1.74's own geometry headers include a header it deprecated, which prints a note per
# translation unit; the fix is Boost's, the noise is ours to silence.
target_compile_definitions(taut_geometry PUBLIC BOOST_ALLOW_DEPRECATED_HEADERS)
# Boost 1.74 snaps overlay input to an integer grid ("rescaling") unless this is defined: a
# union then moves vertices by about 1e-7 of the extent, and a C-obstacle's flat side would no
# longer lie at d_c. Later Boost releases turned rescaling off by default. Public: every
# translation unit that instantiates Boost.Geometry must agree.
target_compile_definitions(taut_geometry PUBLIC BOOST_GEOMETRY_NO_ROBUSTNESS)
