kestrel_gtest(NAME test_perception
  SOURCES
    synthetic_scene.cpp
    pose_buffer_test.cpp
    depth_projection_test.cpp
    voxel_filter_test.cpp
    dbscan_test.cpp
    kalman_test.cpp
    motion_filter_test.cpp
    cluster_measurement_test.cpp
    cluster_split_test.cpp
    tracker_test.cpp
    motion_voting_test.cpp
    perception_test.cpp
  LIBS kestrel_perception kestrel_common)

# The Table I scorer lives with its benchmark; its bookkeeping is tested here.
kestrel_gtest(NAME test_perception_mot_eval
  SOURCES mot_eval_test.cpp ${CMAKE_SOURCE_DIR}/tools/bench/perception/mot_eval.cpp
  LIBS kestrel_common Eigen3::Eigen)
target_include_directories(test_perception_mot_eval PRIVATE ${CMAKE_SOURCE_DIR}/tools/bench/perception)
