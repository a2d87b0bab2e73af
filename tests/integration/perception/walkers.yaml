description: >-
  kestrel-perception end to end: kestrel-sim (walkers_ahead.yaml: two people walking in front of
  the vehicle, a box and a post), kestrel-fc-bridge (vehicle/odometry; takes off on command),
  kestrel-perception; the checker takes off to 1.2 m, then judges perception/obstacles and
  perception/scan against the depth stamps and sim/truth for 12 s.
args:
  tests_dir: tests/integration/perception
  fc_port: "24780"        # kestrel-sim listens here
  bridge_port: "24740"    # the bridge listens here
  duration: "12"
  perception_set: "pose.max_gap_s=0.05"  # one --set for kestrel-perception (the default; to see the checks fail)
processes:
  - name: sim
    command: [kestrel-sim, --scenario, "${tests_dir}/walkers_ahead.yaml", --set, "link.bind_port=${fc_port}",
              --set, "link.remote_port=${bridge_port}", --set, "agents_start=at_start"]
  - name: bridge
    command: [kestrel-fc-bridge, --set, "link.udp.bind_port=${bridge_port}", --set, "link.udp.remote_port=${fc_port}",
              --set, "failsafe.ground_link.source=none"]
    delay_s: 0.5
  - name: perception
    command: [kestrel-perception, --set, "${perception_set}"]
    delay_s: 0.5
  - name: check
    command: [kestrel-test-perception-check, --takeoff-m, "1.2", --duration, "${duration}"]
    exit_with: true
    delay_s: 1.0
