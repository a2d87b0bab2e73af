# Every third-party dependency is found here, once, from Debian packages
# (tools/setup installs them). Components link the imported targets.
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)

find_program(FASTDDSGEN fastddsgen REQUIRED)

# OpenCV's core, imgproc and imgcodecs (PNG coding, the simulator's pictures) as one target,
# kestrel_opencv_draw: Debian ships their -dev packages without OpenCVConfig.cmake (that comes
# with the full libopencv-dev), so the three libraries are found directly.
find_path(KESTREL_OPENCV_INCLUDE_DIR opencv2/imgproc.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(KESTREL_OPENCV_CORE opencv_core REQUIRED)
find_library(KESTREL_OPENCV_IMGPROC opencv_imgproc REQUIRED)
find_library(KESTREL_OPENCV_IMGCODECS opencv_imgcodecs REQUIRED)
add_library(kestrel_opencv_draw INTERFACE)
target_include_directories(kestrel_opencv_draw SYSTEM INTERFACE ${KESTREL_OPENCV_INCLUDE_DIR})
target_link_libraries(kestrel_opencv_draw INTERFACE
  ${KESTREL_OPENCV_IMGCODECS} ${KESTREL_OPENCV_IMGPROC} ${KESTREL_OPENCV_CORE})

# MCAP recordings: chunk compression (zstd, lz4) and CRC-32 (zlib). Debian's liblz4-dev ships no
# CMake package, so both compressors are found through pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(KESTREL_ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(KESTREL_LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(ZLIB REQUIRED)

if(KESTREL_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_program(KESTREL_NODE node)
  if(NOT KESTREL_NODE)
    message(FATAL_ERROR "node (Node.js) not found: the independent-decoder tests need it; run tools/setup")
  endif()
endif()
if(KESTREL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# The librealsense backend of kestrel-capture is optional: Debian does not package it.
if(NOT KESTREL_WITH_REALSENSE STREQUAL "OFF")
  find_package(realsense2 QUIET)
  if(realsense2_FOUND)
    message(STATUS "Kestrel: librealsense2 ${realsense2_VERSION} found; building the RealSense capture backend")
  elseif(KESTREL_WITH_REALSENSE STREQUAL "ON")
    message(FATAL_ERROR "KESTREL_WITH_REALSENSE=ON but librealsense2 was not found")
  else()
    message(STATUS "Kestrel: librealsense2 not found; the RealSense capture backend is not built (replay only)")
  endif()
endif()
