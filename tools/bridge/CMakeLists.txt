# taut bridge: every Taut topic and the mission's scene over the Foxglove WebSocket protocol,
# and the live page (web/, embedded at build) on the same port. Above the DDS layer, below the
# command line.
add_library(taut_bridge STATIC bridge.cpp scene.cpp scene_stream.cpp web_files.cpp)
add_library(taut::bridge ALIAS taut_bridge)
target_include_directories(taut_bridge PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_bridge PUBLIC taut::foxglove taut::dds taut::msgs taut::recording
  PRIVATE taut::util taut::warnings)

# The page's files (web/), embedded (web_files.cpp).
file(GLOB taut_web_files ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
taut_embed_texts(taut_bridge web_files.inc "/" ${taut_web_files})
