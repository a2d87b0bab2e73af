description: >-
  kestrel-bench-goal-latency beside a kestrel-planner: goals one at a time around a wall, still
  odometry, no obstacle list; the planner's goal -> first trajectory time, p50/p99, against its
  own replan time.
args:
  goals: "40"
  out: build/bench/goal_latency.json
processes:
  - name: planner
    command: [kestrel-planner, --set, "process.obstacles_required=false",
              --set, "map.bounds_min_m=[-5.0, -5.0, 0.0]", --set, "map.bounds_max_m=[5.0, 5.0, 3.0]"]
  - name: bench
    command: [kestrel-bench-goal-latency, --goals, "${goals}", --out, "${out}"]
    exit_with: true
