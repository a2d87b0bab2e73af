description: The MAVLink link between kestrel-sim and the bridge is cut for 2 s mid-flight (a relay drops every datagram); the bridge reports it, re-establishes it, and the flight goes on.
args:
  tests_dir: tests/integration/fc_bridge
  fc_port: "24682"            # kestrel-sim listens here
  relay_sim_port: "24672"     # kestrel-sim sends here (the relay)
  relay_bridge_port: "24632"  # the bridge sends here (the relay)
  bridge_port: "24642"        # the bridge listens here
  trigger: /tmp/kestrel-fc-link-drop
processes:
  - name: sim
    command: [kestrel-sim, --scenario, "${tests_dir}/arena.yaml", --set, "link.bind_port=${fc_port}",
              --set, "link.remote_port=${relay_sim_port}"]
  - name: relay
    command: [kestrel-test-udp-relay, --sim-side-port, "${relay_sim_port}", --bridge-side-port, "${relay_bridge_port}",
              --sim-port, "${fc_port}", --bridge-port, "${bridge_port}", --drop-trigger, "${trigger}", --drop-for-s, "2"]
  - name: bridge
    command: [kestrel-fc-bridge, --set, "link.udp.bind_port=${bridge_port}", --set, "link.udp.remote_port=${relay_bridge_port}",
              --set, "failsafe.ground_link.source=none"]
    delay_s: 0.5
  - name: pilot
    command: [kestrel-test-fc-pilot, --name, planner, --scenario, linkdrop, --drop-trigger, "${trigger}"]
    exit_with: true
    delay_s: 1.5
