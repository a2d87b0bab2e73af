# kestrel-bench-planner: the planner's closed-loop scenario benchmark (paper Table II and the
# mixed scenarios, with the ablation). Never run by ctest.
# Its report (results.json, results.md) is a library of its own so tests/unit/bench_planning
# checks it without flying.
kestrel_library(NAME kestrel_bench_planning_report SOURCES report.cpp
  PUBLIC_LIBS kestrel_planning kestrel_sim_world kestrel_common PRIVATE_LIBS kestrel_json)
target_include_directories(kestrel_bench_planning_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
kestrel_benchmark(NAME kestrel-bench-planner
  SOURCES bench_planner_scenarios.cpp closed_loop.cpp
  LIBS kestrel_bench_planning_report kestrel_planning kestrel_sim_world kestrel_sim_vehicle kestrel_mapping kestrel_common
       CLI11::CLI11)
# kestrel-bench-goal-latency: a running kestrel-planner's goal -> first trajectory, p50/p99 against
# its own replan time in the same run (launch: goal_latency.yaml). Never run by ctest.
kestrel_benchmark(NAME kestrel-bench-goal-latency SOURCES goal_latency_main.cpp
  LIBS kestrel_test_program kestrel_mapping_msgs kestrel_test_wait kestrel_runtime kestrel_common spdlog::spdlog)
target_include_directories(kestrel-bench-goal-latency PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration/planner)
