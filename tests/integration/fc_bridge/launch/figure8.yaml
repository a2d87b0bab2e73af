description: kestrel-fc-bridge flies a figure-eight (1.5 m/s peak) on kestrel-sim, no planner; RMS tracking error judged from sim/truth.
args:
  tests_dir: tests/integration/fc_bridge
  fc_port: "24680"        # kestrel-sim listens here (PX4 SITL: 14580)
  bridge_port: "24640"    # the bridge listens here (PX4 SITL sends to 14540)
  rate_hz: "50"
  rms_limit_m: "0.10"
processes:
  - name: sim
    command: [kestrel-sim, --scenario, "${tests_dir}/arena.yaml", --set, "link.bind_port=${fc_port}",
              --set, "link.remote_port=${bridge_port}"]
  - name: bridge
    command: [kestrel-fc-bridge, --set, "link.udp.bind_port=${bridge_port}", --set, "link.udp.remote_port=${fc_port}",
              --set, "setpoints.rate_hz=${rate_hz}", --set, "failsafe.ground_link.source=none"]
    delay_s: 0.5
  - name: pilot
    command: [kestrel-test-fc-pilot, --name, planner, --scenario, figure8, --rms-limit-m, "${rms_limit_m}"]
    exit_with: true
    delay_s: 1.5
