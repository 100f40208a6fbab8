# A project outside Taut that uses an installed Taut: find_package(taut) gives the generated
# types (taut::msgs) and the pure libraries; tests/install/install.sh builds it.
cmake_minimum_required(VERSION 3.22)
project(taut_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(taut 0.1 REQUIRED)
add_executable(publish_state publish_state.cpp)
target_link_libraries(publish_state PRIVATE taut::msgs taut::geometry)
target_compile_definitions(publish_state PRIVATE TAUT_QOS_XML="${taut_DATA_DIR}/qos/taut_qos.xml")
