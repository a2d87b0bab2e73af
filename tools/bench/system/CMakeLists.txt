# kestrel-bench-system: the closed-loop system benchmark (not run by ctest; hours of real time).
kestrel_library(NAME kestrel_bench_system SOURCES system_table.cpp PUBLIC_LIBS kestrel_common PRIVATE_LIBS kestrel_json)
target_include_directories(kestrel_bench_system PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
kestrel_benchmark(NAME kestrel-bench-system SOURCES bench_system_main.cpp LIBS kestrel_bench_system CLI11::CLI11)
