# What several benchmarks share (header only): block_timing.hpp.
add_library(kestrel_bench_common INTERFACE)
target_include_directories(kestrel_bench_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kestrel_bench_common INTERFACE kestrel_common)
