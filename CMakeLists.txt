# Kestrel: one build for the whole stack.
#   cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release && cmake --build build -j2
# tools/setup does exactly this after installing the Debian packages.
cmake_minimum_required(VERSION 3.25)
project(kestrel VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Every executable (components, CLI, tests, benchmarks) lands in build/bin, so
# `kestrel launch` finds its siblings without an install step.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(KESTREL_BUILD_TESTS "Build the unit and integration tests" ON)
option(KESTREL_BUILD_BENCHMARKS "Build the benchmark programs in tools/bench" ON)
set(KESTREL_WITH_REALSENSE AUTO CACHE STRING "Build the librealsense capture backend: AUTO, ON or OFF")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(KestrelHelpers)
include(KestrelDependencies)

add_subdirectory(idl)

# Components in dependency order. Each is a plain C++ library (no DDS) plus a
# thin process; only components/runtime includes Fast DDS headers.
set(KESTREL_COMPONENTS common runtime recording mavlink trajectory sim perception mapping planning fc_bridge capture mission evaluation cli)
foreach(component IN LISTS KESTREL_COMPONENTS)
  if(EXISTS ${CMAKE_SOURCE_DIR}/components/${component}/CMakeLists.txt)
    add_subdirectory(components/${component})
  endif()
endforeach()

if(KESTREL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KESTREL_BUILD_BENCHMARKS)
  add_subdirectory(tools/bench)
endif()
