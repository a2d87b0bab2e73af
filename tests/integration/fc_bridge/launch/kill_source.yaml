description: The trajectory source dies mid-flight; the bridge must brake and hold within 0.5 m of where the vehicle stopped, and keep holding (judged from sim/truth).
args:
  tests_dir: tests/integration/fc_bridge
  fc_port: "24681"
  bridge_port: "24641"
  hold_limit_m: "0.5"
processes:
  - name: sim
    command: [kestrel-sim, --scenario, "${tests_dir}/arena.yaml", --set, "link.bind_port=${fc_port}",
              --set, "link.remote_port=${bridge_port}"]
  - name: bridge
    command: [kestrel-fc-bridge, --set, "link.udp.bind_port=${bridge_port}", --set, "link.udp.remote_port=${fc_port}",
              --set, "failsafe.ground_link.source=none"]
    delay_s: 0.5
  - name: source
    command: [kestrel-test-fc-pilot, --name, planner, --scenario, kill-source, --kill-after-s, "6"]
    required: false
    delay_s: 1.5
  - name: check
    command: [kestrel-test-fc-pilot, --name, checker, --scenario, kill-check, --hold-limit-m, "${hold_limit_m}", --hold-s, "10"]
    exit_with: true
    delay_s: 1.5
