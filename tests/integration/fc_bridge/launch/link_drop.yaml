description: The MAVLink link is cut for 2 s mid-flight; the bridge reports it, re-establishes it, and the flight goes on.
args:
  fc_port: "24582"
  bridge_port: "24542"
  trigger: /tmp/kestrel-fc-link-drop
processes:
  - name: fc
    command: [kestrel-test-sim-fc, --bind-port, "${fc_port}", --remote-port, "${bridge_port}",
              --drop-trigger, "${trigger}", --drop-for-s, "2"]
  - name: bridge
    command: [kestrel-fc-bridge, --set, "link.udp.bind_port=${bridge_port}", --set, "link.udp.remote_port=${fc_port}",
              --set, "failsafe.ground_link.source=none"]
    delay_s: 0.3
  - name: pilot
    command: [kestrel-test-fc-pilot, --name, planner, --scenario, linkdrop, --drop-trigger, "${trigger}"]
    exit_with: true
    delay_s: 1.0
