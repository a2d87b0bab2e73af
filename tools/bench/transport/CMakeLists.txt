kestrel_benchmark(NAME kestrel-bench-transport SOURCES bench_transport.cpp LIBS kestrel_cli_core kestrel_json CLI11::CLI11)
add_dependencies(kestrel-bench-transport kestrel-test-image-pub kestrel-test-image-sub)
