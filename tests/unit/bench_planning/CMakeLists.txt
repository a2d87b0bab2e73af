# The planner benchmark's results.json (tools/bench/planning/report.cpp).
# Built with the benchmarks: it tests a library of tools/bench.
if(NOT KESTREL_BUILD_BENCHMARKS)
  return()
endif()
kestrel_gtest(NAME test_planning_report SOURCES test_planning_report.cpp
  LIBS kestrel_bench_planning_report nlohmann_json::nlohmann_json)
