# kestrel-perception's integration test (tests/integration/perception): the vehicle spawns on the
# floor at the origin facing +x and hovers at 1.2 m; the camera (0.1 m ahead of the body, level)
# sees two people and two static obstacles, all within 5 m (perception's max depth) and
# inside the 87 x 58 degree view the whole time:
#   - walker 0, a cylinder 0.5 m across, 1.75 m tall, crosses the view at x = 3.5 m between
#     y = -2.4 and 0.4 at 1.2 m/s (turns instantly at the ends, every 2.3 s);
#   - walker 1, an ellipsoid 0.6 x 0.6 x 1.7 m, walks to and from the camera along y = 1.5 m
#     between x = 2.2 and 4.8 at 1.0 m/s (every 2.6 s).
# Seen from the camera their angular spans never overlap (walker 0 stays right of +11 degrees,
# walker 1 left of +14), so neither hides the other; walker 0 passes in front of the box.
#   - a box 0.8 x 0.8 x 1.0 m at (5.5, -1.5): walker 0 occludes it part of the time;
#   - a post, radius 0.15 m, 2.5 m tall, at (4.0, 2.6).
name: perception_walkers_ahead
description: "Perception test: two people walking in front of a hovering vehicle, a box and a post"
seed: 1
duration_s: 60.0
bounds: {min: [-2.0, -4.0, 0.0], max: [8.0, 4.0, 3.0]}
floor: true
start: [0.0, 0.0, 1.2]
goal: [1.0, 0.0, 1.2]
vehicle: {radius_m: 0.2, v_max_mps: 1.0, a_max_mps2: 2.0}
static_obstacles:
  boxes:
    - {center: [5.5, -1.5, 0.5], size: [0.8, 0.8, 1.0]}
  cylinders:
    - {center: [4.0, 2.6], radius_m: 0.15, height_m: 2.5}
agents:
  explicit:
    - shape: cylinder
      size: [0.5, 0.5, 1.75]
      motion: waypoints
      waypoints: [{xy: [3.5, -2.4]}, {xy: [3.5, 0.4]}]
      speed_mps: 1.2
      dwell_s: 0.0
      cyclic: false
    - shape: ellipsoid
      size: [0.6, 0.6, 1.7]
      motion: waypoints
      waypoints: [{xy: [4.8, 1.5]}, {xy: [2.2, 1.5]}]
      speed_mps: 1.0
      dwell_s: 0.0
      cyclic: false
