# The paper's first flight (§V): a narrow space with a few obstacles and a man walking toward
# the drone at 1.6 m/s; the paper's speed limit there was 1.5 m/s. A 20 m long, 2.8 m wide
# corridor between two walls; the person walks its length and turns back at the ends.
name: corridor_person
description: "Narrow 20 m corridor, one person walking toward the drone at 1.6 m/s"
seed: 1
duration_s: 30.0
bounds: {min: [0.0, -1.5, 0.0], max: [20.0, 1.5, 3.0]}
floor: true
start: [1.0, 0.0, 1.2]
goal: [19.0, 0.0, 1.2]
vehicle: {radius_m: 0.2, v_max_mps: 1.5, a_max_mps2: 3.0}
static_obstacles:
  walls:
    - {from: [0.0, 1.45], to: [20.0, 1.45], thickness_m: 0.1, height_m: 3.0}
    - {from: [0.0, -1.45], to: [20.0, -1.45], thickness_m: 0.1, height_m: 3.0}
  boxes:
    - {center: [6.0, 1.05, 0.6], size: [0.8, 0.7, 1.2]}     # a cabinet against the left wall
    - {center: [11.0, -1.0, 0.5], size: [1.2, 0.8, 1.0]}    # crates on the right
    - {center: [15.5, 1.1, 1.0], size: [0.6, 0.6, 2.0]}
agents:
  explicit:
    - shape: ellipsoid
      size: [0.6, 0.6, 1.8]
      motion: constant_velocity
      start: [17.0, 0.0]
      velocity_mps: [-1.6, 0.0]
