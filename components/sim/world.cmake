# kestrel_sim_world: scenarios, static obstacles, moving agents, the BVH, the D455 depth renderer,
# ground truth and top-down pictures (README.md, "Simulator world"). No DDS, no OpenCV in headers.

# Debian ships OpenCV's core/imgproc/imgcodecs -dev packages without OpenCVConfig.cmake
# (that comes with the full libopencv-dev), so the three libraries are found directly.
if(NOT TARGET kestrel_opencv_draw)
  find_path(KESTREL_OPENCV_INCLUDE_DIR opencv2/imgproc.hpp PATH_SUFFIXES opencv4 REQUIRED)
  find_library(KESTREL_OPENCV_CORE opencv_core REQUIRED)
  find_library(KESTREL_OPENCV_IMGPROC opencv_imgproc REQUIRED)
  find_library(KESTREL_OPENCV_IMGCODECS opencv_imgcodecs REQUIRED)
  add_library(kestrel_opencv_draw INTERFACE)
  target_include_directories(kestrel_opencv_draw SYSTEM INTERFACE ${KESTREL_OPENCV_INCLUDE_DIR})
  target_link_libraries(kestrel_opencv_draw INTERFACE
    ${KESTREL_OPENCV_IMGCODECS} ${KESTREL_OPENCV_IMGPROC} ${KESTREL_OPENCV_CORE})
endif()

set(_sim_src ${CMAKE_CURRENT_SOURCE_DIR}/src)
kestrel_library(NAME kestrel_sim_world
  SOURCES
    ${_sim_src}/primitives.cpp
    ${_sim_src}/bvh.cpp
    ${_sim_src}/arena.cpp
    ${_sim_src}/agent_motion.cpp
    ${_sim_src}/agents.cpp
    ${_sim_src}/scenario.cpp
    ${_sim_src}/world.cpp
    ${_sim_src}/world_generate.cpp
    ${_sim_src}/world_validate.cpp
    ${_sim_src}/occupancy.cpp
    ${_sim_src}/truth.cpp
    ${_sim_src}/gaussian_table.cpp
    ${_sim_src}/depth_camera.cpp
    ${_sim_src}/depth_camera_config.cpp
    ${_sim_src}/top_down_plot.cpp
  PUBLIC_LIBS kestrel_common Eigen3::Eigen
  PRIVATE_LIBS kestrel_opencv_draw)

# kestrel-sim-draw --scenario NAME [--seed N] [--duration S] --out FILE.png
kestrel_executable(NAME kestrel-sim-draw SOURCES ${_sim_src}/sim_draw_main.cpp
  LIBS kestrel_sim_world CLI11::CLI11)
