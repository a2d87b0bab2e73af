# kestrel-map (map server) parameters. Read strictly (DESIGN.md §5): every key must be present,
# no other key may be, and each value must be in its range, or start-up stops with one line
# naming this file and the key. Override with --set key=value. SI units.

# Voxel edge of both the local grid (map/local) and the OctoMap (map/octomap), m [0.02, 1.0].
# 0.1 m is the paper's grid and perception's voxel-filter leaf, so one filtered point per voxel.
resolution_m: 0.1

# Per-voxel occupancy: each scan adds the hit log-odds to the voxel its ray ends in and the miss
# log-odds to each voxel it crosses (each voxel once per scan, hit winning), the sum clamped, as
# OctoMap does. These are OctoMap's defaults, kept on purpose: the dense grid and the OcTree then
# follow OctoMap's own rule (benchmarked against insertPointCloud), and they suit a fast flight:
#  - one hit takes an unseen voxel (p 0.5) to 0.7, occupied: an obstacle counts at first sight;
#  - a voxel at the upper clamp needs 9 misses (0.3 s at 30 Hz) to clear, so depth noise on a
#    real surface does not punch holes; people who leave are freed at once by Re-Free instead of
#    by fast forgetting, which is what Re-Free is for;
#  - a voxel at the lower clamp needs 3 hits to be marked again (a tenth of a second).
occupancy:
  prob_hit: 0.7              # P(occupied) for the voxel a ray ends in, (0.5, 1)
  prob_miss: 0.4             # P(occupied) for a voxel a ray crosses, (0, 0.5)
  clamp_min: 0.12            # lower clamping bound of P, (0, occupied_threshold)
  clamp_max: 0.97            # upper clamping bound of P, (occupied_threshold, 1)
  occupied_threshold: 0.5    # a voxel is occupied when P >= this (OctoMap's rule), (clamp_min, clamp_max)

# The planner's dense grid around the vehicle (map/local), moving with it.
local:
  size_m: [10.0, 10.0, 4.0]  # extent along x, y, z, m, each [resolution_m, 100]; 10x10x4 m = 400k voxels at 0.1 m
  vehicle_radius_m: 0.25     # the quadrotor's radius (props included), m [0, 2]
  inflation_margin_m: 0.15   # added to the radius; obstacles are inflated by radius + margin, m [0, 2]
  recenter_margin_m: 1.0     # re-centre on the vehicle when it is this far from the grid centre along an axis, m [0, size/2]
  max_voxels: 16000000       # a larger local grid is refused at start-up, voxels [1, 67108864]
  threads: 1                 # threads casting one scan's rays into the local grid (same result for any count), [1, 16]
  odometry_timeout_s: 0.5    # re-centre on vehicle/odometry; with none for this long, on each scan's sensor origin, s [0.01, 10]

# Re-Free (paper §III-C): once perception confirms an obstacle dynamic, every known voxel inside
# its current ellipsoid and every voxel its history footprint boxes touch is set free.
refree:
  enabled: true              # false fuses dynamic obstacles like static ones (for comparison only)
  require_final_class: false # also require perception's class_final flag; false acts on classification == dynamic
  max_half_extent_m: 3.0     # an ellipsoid semi-axis or footprint half extent above this is treated as corrupt, m [0.1, 50]

# The OctoMap runs on its own thread (it must never delay the local grid).
global:
  max_queued_scans: 8        # scans waiting for the OctoMap thread; when full the oldest is dropped (counted), [1, 1000]

persistence:
  prior_map: ""              # OctoMap .bt loaded at start ("" = start empty); unreadable, corrupt or another resolution stops start-up (one line naming the file)
  save_path: "map.bt"        # where a SAVE command without a path, SIGUSR1 and the exit save write (relative: to the working directory)
  save_on_exit: true         # write save_path when the process exits

publish:
  local_rate_hz: 20.0        # map/local, Hz [0.1, 100]
  octomap_rate_hz: 1.0       # map/octomap, Hz [0, 10]; 0 = never
