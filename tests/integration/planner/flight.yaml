description: >-
  kestrel-planner end to end: kestrel-sim (pillar.yaml), kestrel-fc-bridge on its MAVLink link,
  truth-fed scans from its depth frames (no obstacles: process.obstacles_required=false), kestrel-map,
  kestrel-planner; the judge arms, takes off, follows, sends the goal behind the pillar and checks
  latency, continuity, status and the flight in sim/truth.
args:
  tests_dir: tests/integration/planner
  fc_port: "24780"        # kestrel-sim listens here
  bridge_port: "24740"    # kestrel-fc-bridge listens here
  goals: "7,0,1.2"
  timeout_s: "25"
processes:
  - name: sim
    command: [kestrel-sim, --scenario, "${tests_dir}/pillar.yaml", --set, "link.bind_port=${fc_port}",
              --set, "link.remote_port=${bridge_port}"]
  - name: bridge
    command: [kestrel-fc-bridge, --set, "link.udp.bind_port=${bridge_port}", --set, "link.udp.remote_port=${fc_port}",
              --set, "failsafe.ground_link.source=none"]
    delay_s: 0.5
  - name: scans
    command: [kestrel-test-truth-scan-pub]
  - name: map
    command: [kestrel-map, --set, "persistence.save_on_exit=false", --set, "publish.octomap_rate_hz=0"]
  - name: planner
    command: [kestrel-planner, --set, "process.obstacles_required=false",
              --set, "map.bounds_min_m=[-3.0, -5.0, 0.0]", --set, "map.bounds_max_m=[12.0, 5.0, 3.0]"]
  - name: judge
    command: [kestrel-test-planner-flight, --goals, "${goals}", --takeoff-m, "1.2", --goal-timeout-s, "${timeout_s}"]
    exit_with: true
    delay_s: 1.0
