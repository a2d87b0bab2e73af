# MAVLink codec speed: encode and parse rates, with the CRC over the same bytes as the baseline.
kestrel_benchmark(NAME kestrel_bench_mavlink SOURCES mavlink_bench.cpp LIBS kestrel_mavlink kestrel_bench_common kestrel_json)
