# kestrel-planner's integration test with a moving obstacle (tests/integration/planner): an open
# hall; a walker (0.5 x 0.5 x 1.8 m) paces across the line from the take-off point (origin) to the
# goal 9 m ahead, 4.5 m out, back and forth at 1.2 m/s. The planner knows the walker only from
# perception/obstacles (truth-fed) and its footprint in the map.
name: planner_walker
description: "kestrel-planner test: a walker pacing across the flight line"
seed: 1
duration_s: 120.0
bounds: {min: [-3.0, -5.0, 0.0], max: [12.0, 5.0, 3.0]}
floor: true
start: [0.0, 0.0, 1.2]
goal: [9.0, 0.0, 1.2]
vehicle: {radius_m: 0.2, v_max_mps: 2.5, a_max_mps2: 3.0}
agents:
  explicit:
    - shape: ellipsoid
      size: [0.5, 0.5, 1.8]
      motion: waypoints
      waypoints: [{xy: [4.5, -3.5]}, {xy: [4.5, 3.5]}]
      speed_mps: 1.2
