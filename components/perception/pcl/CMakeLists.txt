# PCL at the perception library's boundary (components/perception/README.md, "PCL"). Three small
# libraries, so that each binary links only the PCL it runs:
#   kestrel_perception_pcl            pcl::PointCloud conversions            pcl_common
#   kestrel_perception_pcl_reference  VoxelGrid + EuclideanClusterExtraction pcl_filters, pcl_segmentation, pcl_search
#   kestrel_perception_pcd            PCD files (pcl::io)                    pcl_io (and with it VTK)
# kestrel_perception itself and the flight processes link none of them. PCL's headers stay in
# these libraries' .cpp files and in headers only PCL users include.
# PCL's segmentation depends (through features and 2d) on VTK as an optional library; nothing
# here draws, so VTK is not looked for (its config would also need MPI for C, a language this
# project does not enable).
set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
find_package(PCL 1.13 REQUIRED COMPONENTS common filters segmentation search kdtree)
# pcl_io by its file, not PCL's io component: that component's imported target drags in every
# VTK, Qt and OpenNI target, while only the PCD reader and writer run here. libpcl_io.so carries its own
# dependencies (DT_NEEDED), so binaries link pcl_io alone and the loader finds the rest.
find_library(KESTREL_PCL_IO_LIBRARY pcl_io REQUIRED)
add_library(kestrel_pcl_io INTERFACE)
target_link_libraries(kestrel_pcl_io INTERFACE ${KESTREL_PCL_IO_LIBRARY} pcl_common)

kestrel_library(NAME kestrel_perception_pcl
  SOURCES src/conversions.cpp
  PUBLIC_LIBS kestrel_perception pcl_common)
kestrel_library(NAME kestrel_perception_pcl_reference
  SOURCES src/reference.cpp src/agreement.cpp
  PUBLIC_LIBS kestrel_perception
  PRIVATE_LIBS pcl_filters pcl_segmentation pcl_search pcl_kdtree)
kestrel_library(NAME kestrel_perception_pcd
  SOURCES src/pcd_file.cpp
  PUBLIC_LIBS kestrel_perception_pcl
  PRIVATE_LIBS kestrel_pcl_io)
