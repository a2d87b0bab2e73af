description: The trajectory source dies mid-flight; the bridge must brake and hold within 0.5 m of where the vehicle stopped, and keep holding.
args:
  fc_port: "24581"
  bridge_port: "24541"
  hold_limit_m: "0.5"
processes:
  - name: fc
    command: [kestrel-test-sim-fc, --bind-port, "${fc_port}", --remote-port, "${bridge_port}"]
  - name: bridge
    command: [kestrel-fc-bridge, --set, "link.udp.bind_port=${bridge_port}", --set, "link.udp.remote_port=${fc_port}",
              --set, "failsafe.ground_link.source=none"]
    delay_s: 0.3
  - name: source
    command: [kestrel-test-fc-pilot, --name, planner, --scenario, kill-source, --kill-after-s, "6"]
    required: false
    delay_s: 1.0
  - name: check
    command: [kestrel-test-fc-pilot, --name, checker, --scenario, kill-check, --hold-limit-m, "${hold_limit_m}", --hold-s, "10"]
    exit_with: true
    delay_s: 1.0
