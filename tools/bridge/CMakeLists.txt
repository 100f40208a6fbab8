# taut bridge: every Taut topic and the mission's scene over the Foxglove WebSocket protocol,
# and the live page (web/, embedded at build) on the same port. Above the DDS layer, below the
# command line.
add_library(taut_bridge STATIC bridge.cpp scene.cpp scene_stream.cpp web_files.cpp)
add_library(taut::bridge ALIAS taut_bridge)
target_include_directories(taut_bridge PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_bridge PUBLIC taut::foxglove taut::dds taut::msgs taut::recording
  PRIVATE taut::util taut::warnings)

# The page's files as C++ raw strings (web_files.inc), regenerated when one changes.
file(GLOB taut_web_files ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${taut_web_files})
set(inc "")
foreach(f IN LISTS taut_web_files)
  get_filename_component(name ${f} NAME)
  file(READ ${f} text)
  string(APPEND inc "    {\"/${name}\", R\"taut_web(${text})taut_web\"},\n")
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/web_files.inc.new "${inc}")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/web_files.inc.new
  ${CMAKE_CURRENT_BINARY_DIR}/web_files.inc COPYONLY)
target_include_directories(taut_bridge PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
