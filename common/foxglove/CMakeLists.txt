# The Foxglove WebSocket protocol and a server for it on Boost.Beast, with the static files of
# the live page on the same port. Pure: channels carry opaque payloads (no DDS, no Taut types).
find_package(nlohmann_json 3.11 REQUIRED)
find_package(OpenSSL REQUIRED)  # TLS (https, wss) when a certificate is given
add_library(taut_foxglove STATIC access.cpp protocol.cpp server.cpp)
add_library(taut::foxglove ALIAS taut_foxglove)
target_include_directories(taut_foxglove PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_foxglove PUBLIC Boost::headers Threads::Threads
  PRIVATE OpenSSL::SSL OpenSSL::Crypto nlohmann_json::nlohmann_json taut::warnings)
# GCC 12 reports -Wnull-dereference inside Asio's scheduler once its completion handlers are
# inlined into server.cpp (a false positive in /usr/include/boost/asio).
set_source_files_properties(server.cpp PROPERTIES COMPILE_OPTIONS
  $<$<CXX_COMPILER_ID:GNU>:-Wno-null-dereference>)
