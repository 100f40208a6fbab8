# The data model: every sample that crosses a process boundary. fastddsgen runs at
# build time; its output lands in build/generated/taut/msg and is never committed.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(TAUT_IDL_FILES
  common
  vehicle_state
  sonar_image
  obstacle_map
  planned_path
  actuator_command
  mission_goal
  health
  contact)

set(gen_dir ${CMAKE_BINARY_DIR}/generated/taut/msg)
file(MAKE_DIRECTORY ${gen_dir})
set(all_idl)
foreach(name IN LISTS TAUT_IDL_FILES)
  list(APPEND all_idl ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
endforeach()

set(gen_sources)
foreach(name IN LISTS TAUT_IDL_FILES)
  set(outs ${gen_dir}/${name}.h ${gen_dir}/${name}.cxx
           ${gen_dir}/${name}PubSubTypes.h ${gen_dir}/${name}PubSubTypes.cxx)
  add_custom_command(
    OUTPUT ${outs}
    COMMAND ${FASTDDSGEN} -replace -d ${gen_dir} -I ${CMAKE_CURRENT_SOURCE_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl > ${gen_dir}/${name}.log
    # an edit to common.idl changes every type that includes it
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl ${CMAKE_CURRENT_SOURCE_DIR}/common.idl
    COMMENT "fastddsgen ${name}.idl"
    VERBATIM)
  list(APPEND gen_sources ${gen_dir}/${name}.cxx ${gen_dir}/${name}PubSubTypes.cxx)
endforeach()

add_library(taut_msgs STATIC ${gen_sources})
add_library(taut::msgs ALIAS taut_msgs)
set_target_properties(taut_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Generated code is not ours to lint.
target_compile_options(taut_msgs PRIVATE -w)
target_include_directories(taut_msgs SYSTEM PUBLIC $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(taut_msgs PUBLIC fastcdr fastrtps)
