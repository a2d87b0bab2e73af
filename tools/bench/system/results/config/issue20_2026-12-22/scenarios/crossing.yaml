# The paper's second flight (§V): a man walking across the flight course at about 2 m/s among
# plenty of static obstacles; the drone reached 2.5 m/s. He patrols a lane at x = 15 m across the
# whole area; the drawn obstacles keep clear of his lane. The agents start walking when the stack
# takes control (kestrel-sim agents_start), and the vehicle reaches his lane ~7 s after the goal
# is sent: he is timed to be crossing the course then (y = 0.8 m, walking to -y, at t = 8.6 s).
name: crossing
description: "A person crossing the course at 2 m/s among 40 static obstacles, 30x16x3 m"
seed: 1
duration_s: 30.0
bounds: {min: [0.0, -8.0, 0.0], max: [30.0, 8.0, 3.0]}
floor: true
start: [1.0, 0.0, 1.2]
goal: [29.0, 0.0, 1.2]
vehicle: {radius_m: 0.2, v_max_mps: 2.5, a_max_mps2: 4.0}
static_obstacles:
  random:
    - shape: cylinder
      count: 26
      radius_m: [0.15, 0.45]
      height_m: [3.0, 3.0]
      region: {min: [3.0, -8.0], max: [27.0, 8.0]}
      keep_clear_m: 0.8
      min_gap_m: 1.0
    - shape: box
      count: 14
      size_min: [0.4, 0.4, 1.0]
      size_max: [1.4, 1.4, 3.0]
      random_yaw: true
      region: {min: [3.0, -8.0], max: [27.0, 8.0]}
      keep_clear_m: 0.8
      min_gap_m: 1.0
agents:
  explicit:
    - shape: ellipsoid
      size: [0.6, 0.6, 1.8]
      motion: waypoints
      waypoints: [{xy: [15.0, -4.0]}, {xy: [15.0, 7.0]}, {xy: [15.0, -7.0]}]
      speed_mps: 2.0
      dwell_s: 0.0
      cyclic: true
