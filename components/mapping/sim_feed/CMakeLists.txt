# kestrel_mapping_sim_feed: the map server's inputs made from the simulator (truth-fed scans and
# obstacle lists, a scripted flight), for the mapping tests and benchmarks until perception
# lands. No DDS.
kestrel_library(NAME kestrel_mapping_sim_feed
  SOURCES src/depth_scan.cpp src/truth_obstacles.cpp src/scripted_path.cpp src/sim_feed.cpp src/voxel_truth.cpp
  PUBLIC_LIBS kestrel_mapping kestrel_sim_world)
