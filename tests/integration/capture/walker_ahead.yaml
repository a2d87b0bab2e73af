# kestrel-capture + kestrel-perception integration test (replay_perception.yaml): the camera moves
# slowly forward from the origin (kestrel-test-capture-tum --speed 0.3) while a person crosses the
# view 3.5 m ahead and a box stands to the right; everything within perception's 5 m and inside the
# D455's 87 x 58 degree view for the whole 5 s recording.
name: capture_walker_ahead
description: "Capture replay test: one person crossing 3.5 m ahead of a slowly advancing camera, a box"
seed: 1
duration_s: 30.0
bounds: {min: [-2.0, -4.0, 0.0], max: [8.0, 4.0, 3.0]}
floor: true
start: [0.0, 0.0, 1.2]
goal: [1.0, 0.0, 1.2]
vehicle: {radius_m: 0.2, v_max_mps: 1.0, a_max_mps2: 2.0}
static_obstacles:
  boxes:
    - {center: [5.0, -1.8, 0.5], size: [0.8, 0.8, 1.0]}
agents:
  explicit:
    - shape: cylinder
      size: [0.5, 0.5, 1.75]
      motion: waypoints
      waypoints: [{xy: [3.5, -1.6]}, {xy: [3.5, 1.6]}]
      speed_mps: 1.2
      dwell_s: 0.0
      cyclic: false
