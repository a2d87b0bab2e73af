# Perception benchmarks on simulated frames; they need the simulator library.
if(NOT TARGET kestrel_sim_world)
  message(STATUS "Kestrel: kestrel_sim_world not built; skipping the perception benchmarks")
  return()
endif()
add_library(kestrel_perception_bench_support STATIC table1_report.cpp)
target_include_directories(kestrel_perception_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(kestrel_perception_bench_support PRIVATE ${KESTREL_WARNINGS})
target_link_libraries(kestrel_perception_bench_support PUBLIC kestrel_evaluation kestrel_perception kestrel_common
  PRIVATE kestrel_json)

kestrel_benchmark(NAME bench_perception_table1 SOURCES table1_main.cpp
  LIBS kestrel_perception_bench_support CLI11::CLI11)
# Against PCL's VoxelGrid + EuclideanClusterExtraction (components/perception/pcl); JSON through
# nlohmann-json (Debian's nlohmann-json3-dev).
find_package(nlohmann_json 3 REQUIRED)
kestrel_benchmark(NAME bench_perception_pcl SOURCES pcl_reference_main.cpp
  LIBS kestrel_perception_bench_support kestrel_perception_pcl_reference nlohmann_json::nlohmann_json CLI11::CLI11)
kestrel_benchmark(NAME bench_perception_latency SOURCES latency_main.cpp
  LIBS kestrel_perception_bench_support kestrel_json CLI11::CLI11)
