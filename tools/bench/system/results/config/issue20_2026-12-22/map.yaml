# kestrel-map (map server) parameters (components/mapping/README.md). SI units.
# A bad value stops start-up with one line naming this file and the key (DESIGN.md §5).
# Override with --set key=value.
# Generated from the code's declarations (tools/params-sync): every key is required, unknown keys
# are refused, and each comment is the key's meaning, unit and accepted range.

resolution_m: 0.1               # voxel edge of both the local grid (map/local) and the OctoMap (map/octomap); 0.1 m is the paper's grid and perception's voxel-filter leaf, so one filtered point per voxel, m; range [0.02, 1]

occupancy:                      # per-voxel occupancy: each scan adds the hit log-odds to the voxel its ray ends in and the miss log-odds to each voxel it crosses (each voxel once per scan, hit winning), the sum clamped, as OctoMap does. These are OctoMap's defaults, kept on purpose (components/mapping/README.md, Algorithm, "Update rule", says why)
  prob_hit: 0.7                 # P(occupied) for the voxel a ray ends in, strictly inside the range; range [0.5, 1]
  prob_miss: 0.4                # P(occupied) for a voxel a ray crosses, strictly inside the range; range [0, 0.5]
  clamp_min: 0.12               # lower clamping bound of P, strictly inside the range; range [0, 1]
  clamp_max: 0.97               # upper clamping bound of P, strictly inside the range; range [0, 1]
  occupied_threshold: 0.5       # a voxel is occupied when P >= this (OctoMap's rule); strictly between clamp_min and clamp_max; range [0, 1]

local:                          # the planner's dense grid around the vehicle (map/local), moving with it
  size_m: [10.0, 10.0, 4.0]     # extent along x, y, z; 10 x 10 x 4 m = 400k voxels at 0.1 m, m
  vehicle_radius_m: 0.25        # the quadrotor's radius (props included), m; range [0, 2]
  inflation_margin_m: 0.15      # added to the radius; obstacles are inflated by radius + margin, m; range [0, 2]
  recenter_margin_m: 1.0        # re-centre on the vehicle when it is this far from the grid centre along an axis, m; range [0, 50]
  max_voxels: 16000000          # a larger local grid is refused at start-up, voxels; range [1, 67108864]
  threads: 1                    # threads casting one scan's rays into the local grid (same result for any count); range [1, 16]
  odometry_timeout_s: 0.5       # re-centre on vehicle/odometry; with none for this long, on each scan's sensor origin, s; range [0.01, 10]

refree:                         # Re-Free (paper §III-C): once perception confirms an obstacle dynamic, every known voxel inside its current ellipsoid and every voxel its history footprint boxes touch is set free
  enabled: true                 # false fuses dynamic obstacles like static ones (for comparison only)
  require_final_class: false    # also require perception's class_final flag; false acts on classification == dynamic
  max_half_extent_m: 3.0        # an ellipsoid semi-axis or footprint half extent above this is treated as corrupt, m; range [0.1, 50]

global:                         # the OctoMap runs on its own thread (it must never delay the local grid)
  max_queued_scans: 8           # scans waiting for the OctoMap thread; when full the oldest is dropped (counted); range [1, 1000]

persistence:
  prior_map: ""                 # OctoMap .bt loaded at start ("" = start empty); unreadable, corrupt or another resolution stops start-up (one line naming the file)
  save_path: map.bt             # where a SAVE command without a path, SIGUSR1 and the exit save write (relative: to the working directory)
  save_on_exit: true            # write save_path when the process exits

publish:
  local_rate_hz: 20.0           # map/local, Hz; range [0.1, 100]
  octomap_rate_hz: 1.0          # map/octomap (0: never), Hz; range [0, 10]
