# taut_embed_texts(TARGET INC PREFIX FILE...): each FILE as a C++ initializer
# `{"PREFIX<file name>", R"taut_text(<its text>)taut_text"},` in ${CMAKE_CURRENT_BINARY_DIR}/INC,
# which TARGET's sources #include inside an array (the IDL schemas, the live page). Regenerated
# when a file changes (CMAKE_CONFIGURE_DEPENDS); written through a copy, so an unchanged text
# does not rebuild.
function(taut_embed_texts target inc prefix)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ARGN})
  set(text_inc "")
  foreach(f IN LISTS ARGN)
    get_filename_component(name ${f} NAME)
    file(READ ${f} text)
    string(APPEND text_inc "    {\"${prefix}${name}\", R\"taut_text(${text})taut_text\"},\n")
  endforeach()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${inc}.new "${text_inc}")
  configure_file(${CMAKE_CURRENT_BINARY_DIR}/${inc}.new ${CMAKE_CURRENT_BINARY_DIR}/${inc} COPYONLY)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
endfunction()
