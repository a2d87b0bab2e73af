description: The whole stack flying a simulated scenario - sim, perception, map server, planner, flight-controller bridge, and the mission that flies it and writes the report.
args:
  scenario: crossing
  seed: "0"              # 0: the scenario file's own seed
  report_dir: report
  hover_s: "0"           # > 0: hold the start position this long instead of flying to the goal
  obstacles: perception  # the planner's moving obstacles: perception, or sim (the true agents: the benchmark's upper bound), or none
  obstacles_required: "true"  # must be false with obstacles=none
  refree: "true"         # false: the map keeps everything it sees (with obstacles=none: no dynamic handling at all)
  fc_port: "14580"       # the simulated autopilot's MAVLink port (PX4 SITL's)
  bridge_port: "14540"   # the bridge's MAVLink port
processes:
  - name: sim
    command: [kestrel-sim, --scenario, "${scenario}", --seed, "${seed}",
              --set, "link.bind_port=${fc_port}", --set, "link.remote_port=${bridge_port}"]
  - name: fc_bridge
    command: [kestrel-fc-bridge, --set, "link.udp.bind_port=${bridge_port}", --set, "link.udp.remote_port=${fc_port}"]
  - name: perception
    command: [kestrel-perception]
  - name: map
    command: [kestrel-map, --set, "refree.enabled=${refree}", --set, "persistence.save_path=${report_dir}/map.bt"]
  - name: planner
    # The scenario is also the planner's flight area: its bounds are the flight box, and its
    # vehicle limits cap the planner's (corridor_person: 1.5 m/s, as the paper flew it).
    # map.bound_predictions=false: bounded predictions grow at the walker's speed once he reaches
    # a wall; uncapped that filled the end of the 2.8 m corridor and the hover dodge failed (0 of
    # 3 with, 8 of 8 without). With the 1 m cap (map.bound_prediction_growth_max_m) and today's
    # planner the dodge passes 11 of 14 with them on (10 of 10 off); they save
    # paper_table2_n20_v1 seed 16 with true obstacles, not with perception. So: off.
    command: [kestrel-planner, --flight-area, "${scenario}", --set, "map.bound_predictions=false", --set, "process.obstacles_source=${obstacles}",
              --set, "process.obstacles_required=${obstacles_required}"]
  - name: mission
    command: [kestrel-mission, --report-dir, "${report_dir}", --set, "hover_s=${hover_s}"]
    exit_with: true
    delay_s: 1.0
