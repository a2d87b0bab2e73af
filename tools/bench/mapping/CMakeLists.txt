# The mapping benchmarks (JSON + printed summary); never run by ctest.
#   bench_mapping           timings per frame against OctoMap's insertPointCloud (synthetic room
#                           or a simulator scenario such as paper_table1)
#   bench_mapping_accuracy  recall / false-occupied / ghosts against the simulator's truth (JSON + Markdown)
find_package(octomap REQUIRED)
kestrel_benchmark(NAME bench_mapping SOURCES bench_mapping.cpp synthetic_scene.cpp frame_cache.cpp
  LIBS kestrel_mapping kestrel_evaluation kestrel_json CLI11::CLI11 ${OCTOMAP_LIBRARIES})
target_include_directories(bench_mapping SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
kestrel_benchmark(NAME bench_mapping_accuracy SOURCES map_accuracy.cpp
  LIBS kestrel_mapping kestrel_evaluation kestrel_json CLI11::CLI11)
