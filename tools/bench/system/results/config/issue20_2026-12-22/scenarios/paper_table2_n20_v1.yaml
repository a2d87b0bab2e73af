# Paper Table II, N = 20, v = 1 m/s: a 20 x 20 x 3 m area without static obstacles, 20 people-
# sized agents moving at a constant 1 m/s in random directions and reversing at the bounds; the
# vehicle flies corner to corner (26.9 m straight; the paper's trajectories are 30-36 m long).
# Units are in the key names; every key is described in components/sim/README.md.
name: paper_table2_n20_v1
description: "Table II: 20 agents at 1 m/s bouncing in 20x20x3 m, no static obstacles"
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
      motion: constant_velocity
      speed_mps: [1.0, 1.0]
      keep_clear_m: 2.0
