# kestrel-bench-planner: the planner's closed-loop scenario benchmark (paper Table II and the
# mixed scenarios, with the ablation). Never run by ctest.
kestrel_benchmark(NAME kestrel-bench-planner
  SOURCES bench_planner_scenarios.cpp closed_loop.cpp report.cpp
  LIBS kestrel_planning kestrel_sim_world kestrel_sim_vehicle kestrel_mapping kestrel_common CLI11::CLI11)
