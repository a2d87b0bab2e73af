# kestrel-mission: flies the simulator's scenario through the stack and judges it by ground truth
# (components/mission/README.md). Every key is required.
required_components: [sim, perception, map, planner, fc_bridge]  # health keys that must be alive throughout
startup_timeout_s: 60.0     # for every component, the flight-controller link and sim/truth, s
takeoff_altitude_m: 0.0     # 0: the scenario's start altitude, m
takeoff_timeout_s: 30.0     # from TAKEOFF to airborne, s
goal_timeout_s: 120.0       # from the goal being sent to sim/truth goal_reached, s
land_timeout_s: 30.0        # from LAND to landed and disarmed, s
command_timeout_s: 10.0     # a command without a final answer after this has failed, s
health_timeout_s: 3.0       # a required component silent this long aborts the flight, s
perception_gate_m: 1.0      # a dynamic obstacle matches a true agent within this distance, m
hover_s: 0.0                # > 0: hold the start position this long instead of flying to the goal (dodge test), s
report_dir: report          # report/<scenario>_seed<N>/{report.md, report.json, flight.png}
