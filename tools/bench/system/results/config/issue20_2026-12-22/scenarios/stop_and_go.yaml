# Standstills in the flight path, for the map's Re-Free (paper §III-C): three people who stand
# still for several seconds (so a map fuses them as static) and then walk away, in a 20 x 8 m hall.
name: stop_and_go
description: "Three stop-and-go people standing in the path, 20x8x3 m"
seed: 1
duration_s: 30.0
bounds: {min: [0.0, -4.0, 0.0], max: [20.0, 4.0, 3.0]}
floor: true
start: [1.0, 0.0, 1.2]
goal: [19.0, 0.0, 1.2]
vehicle: {radius_m: 0.2, v_max_mps: 2.5, a_max_mps2: 4.0}
static_obstacles:
  boxes:
    - {center: [5.0, 2.5, 0.75], size: [1.0, 1.0, 1.5]}
    - {center: [13.0, -2.5, 1.0], size: [1.0, 1.0, 2.0], yaw_deg: 30.0}
  cylinders:
    - {center: [10.0, 3.0], radius_m: 0.3, height_m: 3.0}
agents:
  explicit:
    - shape: ellipsoid              # stands on the course for 6 s, then walks off sideways
      size: [0.6, 0.6, 1.8]
      motion: stop_and_go
      start: [7.0, 0.2]
      velocity_mps: [0.0, 1.2]
      go_s: 3.0
      stop_s: 6.0
      phase_s: 3.0                  # t = 0 is the start of a standstill
    - shape: cylinder
      size: [0.5, 0.5, 1.7]
      motion: stop_and_go
      start: [12.0, -1.5]
      velocity_mps: [0.0, 1.0]
      go_s: 2.5
      stop_s: 4.0
      phase_s: 0.0
    - shape: ellipsoid
      size: [0.6, 0.6, 1.8]
      motion: stop_and_go
      start: [16.0, 1.0]
      velocity_mps: [-0.8, -0.6]
      go_s: 4.0
      stop_s: 3.0
      phase_s: 5.0
