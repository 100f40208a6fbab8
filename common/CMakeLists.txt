add_subdirectory(util)
add_subdirectory(config)
add_subdirectory(dds)
add_subdirectory(runtime)
