description: The bridge flies a figure-eight (1.5 m/s peak) on the simulated PX4 flight controller, no planner; RMS tracking error judged from vehicle/odometry.
args:
  fc_port: "24580"        # the flight controller listens here (PX4 SITL: 14580)
  bridge_port: "24540"    # the bridge listens here (PX4 SITL sends to 14540)
  rate_hz: "50"
  rms_limit_m: "0.10"
processes:
  - name: fc
    command: [kestrel-test-sim-fc, --bind-port, "${fc_port}", --remote-port, "${bridge_port}"]
  - name: bridge
    command: [kestrel-fc-bridge, --set, "link.udp.bind_port=${bridge_port}", --set, "link.udp.remote_port=${fc_port}",
              --set, "setpoints.rate_hz=${rate_hz}", --set, "failsafe.ground_link.source=none"]
    delay_s: 0.3
  - name: pilot
    command: [kestrel-test-fc-pilot, --name, planner, --scenario, figure8, --rms-limit-m, "${rms_limit_m}"]
    exit_with: true
    delay_s: 1.0
