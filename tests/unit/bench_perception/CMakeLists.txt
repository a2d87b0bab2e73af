# The perception benchmark's table1.json (tools/bench/perception/table1_report.cpp).
# Built with the benchmarks: it tests a library of tools/bench.
if(NOT KESTREL_BUILD_BENCHMARKS)
  return()
endif()
kestrel_gtest(NAME test_table1_report SOURCES test_table1_report.cpp
  LIBS kestrel_perception_bench_support nlohmann_json::nlohmann_json)
