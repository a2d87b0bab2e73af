# kestrel_sim_world: scenarios, static obstacles, moving agents, the BVH, the D455 depth renderer,
# ground truth and top-down pictures (README.md, "Simulator world"). No DDS, no OpenCV in headers.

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
