cmake_minimum_required(VERSION 3.22)
project(taut VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TAUT_WERROR "Treat warnings as errors (on in CI)" OFF)
option(TAUT_BUILD_TESTS "Build the test tiers" ON)
option(TAUT_FUZZ "Build the fuzz targets for libFuzzer (clang; tools/fuzz)" OFF)

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)

# Warnings for hand-written code; generated code gets none (see idl/).
add_library(taut_warnings INTERFACE)
target_compile_options(taut_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual
  -Wconversion -Wno-sign-conversion -Wnull-dereference -Wdouble-promotion -Wformat=2
  -Wimplicit-fallthrough
  # GCC 12 reports false -Wrestrict on std::string concatenation at -O2 (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(TAUT_WERROR)
  target_compile_options(taut_warnings INTERFACE -Werror)
endif()
if(TAUT_FUZZ)
  # Everything the fuzz targets reach is instrumented for coverage and checked by ASan/UBSan.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
add_library(taut::warnings ALIAS taut_warnings)

# The binaries find their data in share/taut beside bin/ (common/util/data_path.hpp): in the
# build tree that is a link to deploy/, as installed it is a copy (cmake/TautInstall.cmake).
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/deploy ${CMAKE_BINARY_DIR}/share/taut SYMBOLIC)

include(cmake/TautEmbed.cmake)
add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(components)
add_subdirectory(tools/harness)
add_subdirectory(tools/bridge)
add_subdirectory(tools/taut)

# The pure libraries, every library of common/ outside its DDS-side folders: the build
# refuses any of them a path to DDS or a header of a library it does not link
# (cmake/TautPure.cmake).
include(cmake/TautPure.cmake)
taut_check_pure_folders()

include(cmake/TautInstall.cmake)

if(TAUT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
