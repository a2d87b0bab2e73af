# The mapping benchmark (JSON + printed summary); never run by ctest.
find_package(octomap REQUIRED)
kestrel_benchmark(NAME bench_mapping SOURCES bench_mapping.cpp synthetic_scene.cpp frame_cache.cpp
  LIBS kestrel_mapping kestrel_common CLI11::CLI11 ${OCTOMAP_LIBRARIES})
target_include_directories(bench_mapping SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
