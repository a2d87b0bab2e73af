# kestrel-mission: flies the simulator's scenario through the stack and judges it by ground truth
# (components/evaluation/README.md).
# Generated from the code's declarations (tools/params-sync): every key is required, unknown keys
# are refused, and each comment is the key's meaning, unit and accepted range.

required_components: [sim, perception, map, planner, fc_bridge] # health keys that must be alive throughout
startup_timeout_s: 60.0         # for every component, the flight-controller link and sim/truth, s; range [1, 600]
takeoff_altitude_m: 0.0         # 0: the scenario's start altitude, m; range [0, 50]
takeoff_timeout_s: 30.0         # from TAKEOFF to airborne, s; range [1, 600]
goal_timeout_s: 120.0           # from the goal being sent to sim/truth goal_reached, s; range [1, 3600]
land_timeout_s: 30.0            # from LAND to landed and disarmed, s; range [1, 600]
command_timeout_s: 10.0         # a command without a final answer after this has failed, s; range [0.5, 120]
health_timeout_s: 3.0           # a required component silent this long aborts the flight, s; range [1.5, 60]
perception_gate_m: 1.0          # a dynamic obstacle matches a true agent within this distance, m; range [0.1, 5]
hover_s: 0.0                    # > 0: hold where the climb ended this long instead of flying to the goal (the dodge test); success is then zero collisions, s; range [0, 3600]
end_at_first_collision: false   # true: the first collision ends the flight there (outcome 'collided …', then LAND), as it would end a real one; success is judged the same, but collisions then counts only that first contact (kestrel-bench-system --end-at-first-collision sets it for the dense worlds)
report_dir: report              # report/<scenario>_seed<N>/{report.md, report.json, flight.png}; --report-dir overrides
