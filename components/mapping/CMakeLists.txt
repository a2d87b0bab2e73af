# kestrel_mapping: the map server's library (no DDS). The planner-facing LocalGrid, the dense
# local occupancy map with ray casting and Re-Free, and the global OctoMap with .bt persistence.
# OctoMap is private: no public header includes it.
find_package(octomap REQUIRED)

kestrel_library(NAME kestrel_mapping
  SOURCES
    src/local_grid.cpp src/bit_rows.cpp src/params.cpp src/scan_rays.cpp src/local_map.cpp
    src/worker_pool.cpp src/bt_format.cpp src/global_map.cpp src/async_global_map.cpp src/map_server_config.cpp src/map_server.cpp
  PUBLIC_LIBS kestrel_common Eigen3::Eigen Threads::Threads
  PRIVATE_LIBS ${OCTOMAP_LIBRARIES})
target_include_directories(kestrel_mapping SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_include_directories(kestrel_mapping PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

# The process kestrel-map: message conversions (a library: the integration test's programs and
# the unit tests use them too) and the thin shell around MapServer.
if(TARGET kestrel_runtime)
  kestrel_msgs_library(NAME kestrel_mapping_msgs SOURCES process/map_messages.cpp INCLUDE_DIR process LIBS kestrel_mapping)
  kestrel_executable(NAME kestrel-map
    SOURCES main.cpp process/map_process.cpp
    LIBS kestrel_mapping_msgs kestrel_runtime spdlog::spdlog)
endif()

# PCD export (links PCL's I/O): kestrel-map-export (.bt -> PCD) and kestrel-scan-pcd
# (perception/scan -> PCD). kestrel-map links neither.
if(TARGET kestrel_perception_pcd)
  add_subdirectory(pcd_export)
endif()
