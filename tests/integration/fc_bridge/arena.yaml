# An empty arena for the bridge's flight tests: the vehicle spawns at the origin (on the floor
# below `start`), facing +x; the figure-eights (+-1.5 m by +-0.75 m at 1.5 m height) stay well inside.
name: fc_bridge_arena
description: "Empty 12x12x4 m arena for kestrel-fc-bridge's flight tests"
seed: 1
duration_s: 600.0
bounds: {min: [-6.0, -6.0, 0.0], max: [6.0, 6.0, 4.0]}
floor: true
start: [0.0, 0.0, 1.5]
goal: [3.0, 0.0, 1.5]
vehicle: {radius_m: 0.2, v_max_mps: 2.5, a_max_mps2: 4.0}
