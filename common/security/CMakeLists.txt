# DDS Security material (CA, identities, signed governance and permissions): std and OpenSSL,
# no DDS (common/dds hands the files to Fast DDS).
find_package(OpenSSL REQUIRED)
add_library(taut_security STATIC security.cpp openssl.cpp documents.cpp xml.cpp)
add_library(taut::security ALIAS taut_security)
target_include_directories(taut_security PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/taut>)
target_link_libraries(taut_security PUBLIC OpenSSL::Crypto PRIVATE taut::warnings)
