# kestrel_perception: the perception library of paper §III (no DDS). The process
# (kestrel-perception, main.cpp) comes with the DDS runtime.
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
