kestrel_benchmark(NAME kestrel-bench-transport SOURCES bench_transport.cpp LIBS kestrel_cli_core kestrel_json CLI11::CLI11)
add_dependencies(kestrel-bench-transport kestrel-test-image-pub kestrel-test-image-sub)
# kestrel-bench-stream-rate: rates and periods of running processes' topics (default: kestrel-sim's
# depth, kestrel-map's map/local; launch sim_map_streams.yaml) against a bare publisher in the
# same run.
kestrel_benchmark(NAME kestrel-bench-stream-rate SOURCES stream_rate.cpp LIBS kestrel_runtime kestrel_common CLI11::CLI11)
add_dependencies(kestrel-bench-stream-rate kestrel-test-image-pub kestrel-test-truth-scan-pub)
