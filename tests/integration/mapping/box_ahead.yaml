# The map server's integration test (tests/integration/mapping): the vehicle stands on the
# ground at the origin facing +x (towards the goal), a 1 x 1 x 1.5 m box 3 m ahead. The test
# raises the camera to 1 m above the body (--set camera.extrinsic.translation_m), so it looks
# level at the box's face x = 3.0 m, y in [-0.5, 0.5], z in [0, 1.5]. No agents.
name: box_ahead
description: "Map server test: a box 3 m in front of the vehicle on the ground"
seed: 1
duration_s: 60.0
bounds: {min: [-2.0, -4.0, 0.0], max: [10.0, 4.0, 3.0]}
floor: true
start: [0.0, 0.0, 1.0]
goal: [8.0, 0.0, 1.0]
vehicle: {radius_m: 0.2, v_max_mps: 1.0, a_max_mps2: 2.0}
static_obstacles:
  boxes:
    - {center: [3.5, 0.0, 0.75], size: [1.0, 1.0, 1.5]}
