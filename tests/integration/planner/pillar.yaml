# kestrel-planner's integration test (tests/integration/planner): the vehicle takes off from the
# origin facing +x; a 0.6 x 1.2 m pillar 3.5 m ahead reaches the ceiling, so the planner (altitude
# band 0.5-2.0 m) must go round it to the goal 7 m ahead. No agents.
name: planner_pillar
description: "kestrel-planner test: a floor-to-ceiling pillar between take-off and goal"
seed: 1
duration_s: 120.0
bounds: {min: [-3.0, -5.0, 0.0], max: [12.0, 5.0, 3.0]}
floor: true
start: [0.0, 0.0, 1.2]
goal: [7.0, 0.0, 1.2]
vehicle: {radius_m: 0.2, v_max_mps: 2.5, a_max_mps2: 3.0}
static_obstacles:
  boxes:
    - {center: [3.5, 0.0, 1.5], size: [0.6, 1.2, 3.0]}
