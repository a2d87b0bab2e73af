kestrel_gtest(NAME test_mapping_local_grid SOURCES test_local_grid.cpp LIBS kestrel_mapping)
kestrel_gtest(NAME test_mapping_local_map SOURCES test_local_map.cpp LIBS kestrel_mapping)
kestrel_gtest(NAME test_mapping_refree SOURCES test_refree.cpp LIBS kestrel_mapping)
# Links OctoMap itself as the independent reader/baseline.
find_package(octomap REQUIRED)
kestrel_gtest(NAME test_mapping_global_map SOURCES test_global_map.cpp LIBS kestrel_mapping ${OCTOMAP_LIBRARIES})
target_include_directories(test_mapping_global_map SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
kestrel_gtest(NAME test_mapping_map_server SOURCES test_map_server.cpp LIBS kestrel_mapping)
