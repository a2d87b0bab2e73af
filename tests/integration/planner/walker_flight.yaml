description: >-
  kestrel-planner with a moving obstacle: kestrel-sim (walker.yaml), kestrel-fc-bridge, truth-fed
  perception (perception/scan with point classes and perception/obstacles at the depth stamps;
  process.obstacles_required, the default), kestrel-map, kestrel-planner. The judge flies to the goal past the walker and back; 1 s into the
  way back it stops the obstacle stream (the planner must brake and report), then restores it (the
  planner must recover and arrive).
args:
  tests_dir: tests/integration/planner
  fc_port: "24781"
  bridge_port: "24741"
  stop_file: /tmp/kestrel-planner-walker-stop
  goals: "9,0,1.2;0,0,1.2"
  stale_leg: "2"          # 0: the obstacle stream is never cut (measurement runs with more goals)
  planner_log: info
processes:
  - name: sim
    command: [kestrel-sim, --scenario, "${tests_dir}/walker.yaml", --set, "link.bind_port=${fc_port}",
              --set, "link.remote_port=${bridge_port}"]
  - name: bridge
    command: [kestrel-fc-bridge, --set, "link.udp.bind_port=${bridge_port}", --set, "link.udp.remote_port=${fc_port}",
              --set, "failsafe.ground_link.source=none"]
    delay_s: 0.5
  - name: perception
    command: [kestrel-test-truth-perception-pub, --scenario, "${tests_dir}/walker.yaml", --stop-file, "${stop_file}"]
  - name: map
    command: [kestrel-map, --set, "persistence.save_on_exit=false", --set, "publish.octomap_rate_hz=0"]
  - name: planner
    command: [kestrel-planner, --set, "map.bounds_min_m=[-3.0, -5.0, 0.0]", --set, "map.bounds_max_m=[12.0, 5.0, 3.0]",
              --log-level, "${planner_log}"]
  - name: judge
    command: [kestrel-test-planner-flight, --goals, "${goals}", --takeoff-m, "1.2", --goal-timeout-s, "25",
              --obstacles, "yes", --stale-leg, "${stale_leg}", --stop-file, "${stop_file}"]
    exit_with: true
    delay_s: 1.0
