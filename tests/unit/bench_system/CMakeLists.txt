# The system benchmark's table, and its reading of the report.json kestrel-mission writes.
# Built with the benchmarks: it tests a library of tools/bench.
if(NOT KESTREL_BUILD_BENCHMARKS)
  return()
endif()
kestrel_gtest(NAME test_system_table SOURCES test_system_table.cpp
  LIBS kestrel_bench_system kestrel_evaluation nlohmann_json::nlohmann_json)
