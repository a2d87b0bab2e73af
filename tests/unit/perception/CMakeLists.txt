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


# Against PCL (components/perception/pcl): the conversions, PCD files, and PCL's VoxelGrid +
# EuclideanClusterExtraction as the reference for the voxel grid and DBSCAN.
kestrel_gtest(NAME test_perception_pcl
  SOURCES synthetic_scene.cpp pcl_conversions_test.cpp pcl_pcd_file_test.cpp pcl_reference_test.cpp
  LIBS kestrel_perception_pcd kestrel_perception_pcl_reference kestrel_pcl_io)
if(TARGET kestrel_sim_world)
  kestrel_gtest(NAME test_perception_pcl_sim SOURCES pcl_reference_sim_test.cpp
    LIBS kestrel_perception_pcl_reference kestrel_sim_world kestrel_common)
endif()
