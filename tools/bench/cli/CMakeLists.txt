# kestrel-bench-supervisor: running and stopping a two-process launch with kestrel launch's
# supervisor, against the same processes handled by hand in the same run. Never run by ctest.
kestrel_benchmark(NAME kestrel-bench-supervisor SOURCES supervisor_stop.cpp LIBS kestrel_cli_core kestrel_common CLI11::CLI11)
