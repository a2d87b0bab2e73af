# What replaying and recording depth costs per 848x480 frame (PNG decode + unit conversion, PNG
# encode at three compression levels, file sizes). Prints JSON; never run by ctest.
kestrel_benchmark(NAME kestrel_bench_capture SOURCES capture_bench.cpp
  LIBS kestrel_capture kestrel_sim_world kestrel_json)
