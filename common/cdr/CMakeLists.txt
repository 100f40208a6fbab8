# The sample header read straight from CDR bytes (pure, header-only: std only), for the DDS
# layer's pass-through readers and for reading recordings back.
add_library(taut_cdr INTERFACE)
add_library(taut::cdr ALIAS taut_cdr)
target_include_directories(taut_cdr INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/taut>)
