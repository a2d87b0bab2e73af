# A 40 m long, 3 m wide corridor (2.8 m between its walls) with 50 agents walking at 0.5-2 m/s
# in random directions, bouncing off the walls and the ends.
name: dense_corridor
description: "40x3x3 m corridor, 50 agents at 0.5-2 m/s"
seed: 1
duration_s: 40.0
bounds: {min: [0.0, -1.5, 0.0], max: [40.0, 1.5, 3.0]}
floor: true
start: [1.0, 0.0, 1.2]
goal: [39.0, 0.0, 1.2]
vehicle: {radius_m: 0.2, v_max_mps: 2.5, a_max_mps2: 4.0}
static_obstacles:
  walls:
    - {from: [0.0, 1.45], to: [40.0, 1.45], thickness_m: 0.1, height_m: 3.0}
    - {from: [0.0, -1.45], to: [40.0, -1.45], thickness_m: 0.1, height_m: 3.0}
agents:
  random:
    - count: 50
      shape: ellipsoid
      size: [0.6, 0.6, 1.8]
      motion: constant_velocity
      speed_mps: [0.5, 2.0]
      keep_clear_m: 2.0
