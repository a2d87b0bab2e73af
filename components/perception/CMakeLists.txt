# kestrel_perception: the perception library of paper §III (no DDS), and kestrel-perception,
# the process around it (main.cpp + process/, the only files here that see DDS types).
kestrel_library(NAME kestrel_perception
  SOURCES
    src/pose_buffer.cpp
    src/depth_projection.cpp
    src/voxel_filter.cpp
    src/dbscan.cpp
    src/cluster_measurement.cpp
    src/cluster_split.cpp
    src/kalman.cpp
    src/motion_filter.cpp
    src/classification.cpp
    src/tracker.cpp
    src/motion_voting.cpp
    src/perception_config.cpp
    src/health.cpp
    src/perception.cpp
  PUBLIC_LIBS kestrel_common Eigen3::Eigen)

if(TARGET kestrel_runtime)
  # Message conversions: a library of their own so the integration test's programs use them too.
  kestrel_msgs_library(NAME kestrel_perception_msgs SOURCES process/perception_messages.cpp INCLUDE_DIR process LIBS kestrel_perception)
  kestrel_executable(NAME kestrel-perception
    SOURCES main.cpp process/perception_process.cpp
    LIBS kestrel_perception_msgs kestrel_runtime spdlog::spdlog Threads::Threads)
endif()

# PCL adapters (conversions, the reference VoxelGrid + Euclidean clustering, PCD files): tools,
# tests and benchmarks link them; kestrel_perception and kestrel-perception do not.
add_subdirectory(pcl)
