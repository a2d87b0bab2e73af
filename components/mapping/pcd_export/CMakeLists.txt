# PCD export of the global map (README, "PCD export"): the occupied voxel centres of a GlobalMap
# (kestrel_mapping_export, no PCL) and the offline tool kestrel-map-export, which writes them
# with PCL's I/O (kestrel_perception_pcd). kestrel-map itself links neither: the map server keeps
# saving .bt, and a .bt becomes a .pcd off the vehicle.
kestrel_library(NAME kestrel_mapping_export
  SOURCES src/occupied_voxels.cpp
  PUBLIC_LIBS kestrel_mapping)
kestrel_executable(NAME kestrel-map-export
  SOURCES map_export_main.cpp
  LIBS kestrel_mapping_export kestrel_perception_pcd CLI11::CLI11)

# kestrel-scan-pcd: perception/scan -> one PCD per scan, decoded as kestrel-map decodes it.
if(TARGET kestrel_mapping_msgs)
  kestrel_library(NAME kestrel_scan_pcd
    SOURCES src/scan_pcd_writer.cpp
    PUBLIC_LIBS kestrel_mapping_msgs kestrel_perception_pcd)
  kestrel_executable(NAME kestrel-scan-pcd
    SOURCES scan_pcd_main.cpp
    LIBS kestrel_scan_pcd kestrel_runtime spdlog::spdlog)
endif()
