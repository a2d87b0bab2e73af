# bench_sim_render: 848x480 depth render time (median, p99) against per-pixel BVH ray casting
# and brute force. Writes JSON; never run by ctest.
kestrel_benchmark(NAME bench_sim_render SOURCES render_bench.cpp LIBS kestrel_sim_world kestrel_json CLI11::CLI11)
