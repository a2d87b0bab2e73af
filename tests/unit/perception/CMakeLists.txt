kestrel_gtest(NAME test_perception
  SOURCES
    synthetic_scene.cpp
    pose_buffer_test.cpp
    depth_projection_test.cpp
    voxel_filter_test.cpp
    dbscan_test.cpp
    kalman_test.cpp
    tracker_test.cpp
    motion_voting_test.cpp
    perception_test.cpp
  LIBS kestrel_perception kestrel_common)
