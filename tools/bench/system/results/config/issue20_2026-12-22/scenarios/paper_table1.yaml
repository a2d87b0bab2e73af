# Paper Table I (perception accuracy): a 40 x 10 x 3 m world with static obstacles and walking
# agents. The vehicle flies its length; perception is scored against the agents' true state.
# Two of the walkers stop and go, so standstills exercise Re-Free. Agents bounce off obstacles.
name: paper_table1
description: "Table I: 40x10x3 m, 40 static obstacles, 10 walking agents (2 stop-and-go)"
seed: 1
duration_s: 40.0
bounds: {min: [0.0, -5.0, 0.0], max: [40.0, 5.0, 3.0]}
floor: true
start: [1.0, 0.0, 1.2]
goal: [39.0, 0.0, 1.2]
vehicle: {radius_m: 0.2, v_max_mps: 2.5, a_max_mps2: 4.0}
static_obstacles:
  random:
    - shape: cylinder              # posts and trunks
      count: 24
      radius_m: [0.15, 0.4]
      height_m: [3.0, 3.0]
      region: {min: [3.0, -5.0], max: [37.0, 5.0]}
      keep_clear_m: 1.0
      min_gap_m: 1.0
    - shape: box                   # crates, cabinets, pillars
      count: 16
      size_min: [0.4, 0.4, 0.8]
      size_max: [1.2, 1.2, 3.0]
      random_yaw: true
      region: {min: [3.0, -5.0], max: [37.0, 5.0]}
      keep_clear_m: 1.0
      min_gap_m: 1.0
agents:
  random:
    - count: 5
      shape: ellipsoid
      size: [0.6, 0.6, 1.8]
      motion: constant_velocity
      speed_mps: [0.8, 1.6]
      keep_clear_m: 2.0
    - count: 3
      shape: cylinder
      size: [0.5, 0.5, 1.7]
      motion: constant_velocity
      speed_mps: [0.8, 1.6]
      keep_clear_m: 2.0
    - count: 2
      shape: ellipsoid
      size: [0.6, 0.6, 1.8]
      motion: stop_and_go
      speed_mps: [0.8, 1.4]
      go_s: [3.0, 6.0]
      stop_s: [2.0, 4.0]
      keep_clear_m: 2.0
