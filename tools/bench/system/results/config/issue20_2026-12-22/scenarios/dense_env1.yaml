# At the scale of the strongest recent published dynamic-obstacle benchmark: 50 x 50 x 3 m,
# 200 static obstacles and 100 agents at 0.5-3 m/s bouncing off the bounds and the obstacles.
name: dense_env1
description: "50x50x3 m, 200 static obstacles, 100 agents at 0.5-3 m/s"
seed: 1
duration_s: 60.0
bounds: {min: [-25.0, -25.0, 0.0], max: [25.0, 25.0, 3.0]}
floor: true
start: [-23.0, 0.0, 1.2]
goal: [23.0, 0.0, 1.2]
vehicle: {radius_m: 0.2, v_max_mps: 2.5, a_max_mps2: 4.0}
static_obstacles:
  random:
    - shape: cylinder
      count: 120
      radius_m: [0.2, 0.5]
      height_m: [3.0, 3.0]
      keep_clear_m: 1.5
      min_gap_m: 0.8
    - shape: box
      count: 80
      size_min: [0.5, 0.5, 1.0]
      size_max: [1.5, 1.5, 3.0]
      random_yaw: true
      keep_clear_m: 1.5
      min_gap_m: 0.8
agents:
  random:
    - count: 60
      shape: ellipsoid
      size: [0.6, 0.6, 1.8]
      motion: constant_velocity
      speed_mps: [0.5, 3.0]
      keep_clear_m: 2.0
    - count: 40
      shape: cylinder
      size: [0.6, 0.6, 1.8]
      motion: constant_velocity
      speed_mps: [0.5, 3.0]
      keep_clear_m: 2.0
