# kestrel_mapping: the map server's library (no DDS). The planner-facing LocalGrid, the dense
# local occupancy map with ray casting and Re-Free, and the global OctoMap with .bt persistence.
kestrel_library(NAME kestrel_mapping
  SOURCES src/local_grid.cpp src/bit_rows.cpp
  PUBLIC_LIBS kestrel_common Eigen3::Eigen)
