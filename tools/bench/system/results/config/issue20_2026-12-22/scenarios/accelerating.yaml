# Agents whose constant-velocity prediction is wrong: the Table II area (20 x 20 x 3 m, no static
# obstacles), 20 agents starting at 1 m/s that draw a new random acceleration of 1-5 m/s^2 every
# 0.5 s, speed kept within 0.3-3 m/s, bouncing at the bounds.
name: accelerating
description: "20 agents with random accelerations of 1-5 m/s^2 in 20x20x3 m"
seed: 1
duration_s: 30.0
bounds: {min: [-10.0, -10.0, 0.0], max: [10.0, 10.0, 3.0]}
floor: true
start: [-9.5, -9.5, 1.2]
goal: [9.5, 9.5, 1.2]
vehicle: {radius_m: 0.2, v_max_mps: 2.5, a_max_mps2: 4.0}
agents:
  random:
    - count: 20
      shape: ellipsoid
      size: [0.6, 0.6, 1.8]
      motion: random_acceleration
      speed_mps: [1.0, 1.0]        # initial speed
      accel_mps2: [1.0, 5.0]       # magnitude of each drawn acceleration
      speed_range_mps: [0.3, 3.0]  # speeds stay within this
      segment_s: 0.5               # a new acceleration every segment_s
      keep_clear_m: 2.0
