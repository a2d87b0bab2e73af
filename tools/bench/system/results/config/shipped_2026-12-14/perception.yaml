# kestrel-perception: occlusion-aware dynamic perception (paper §III).
# Every key is required; an unknown or ill-typed key stops start-up naming this file and the key.
# Units: metres, seconds, m/s, radians; depth images are millimetres. [a, b] is the accepted range.
# Defaults are the paper's §V values where it gives them (xi = delta = 0.3 s, v_d = 0.2 m/s,
# l_abs = 100, l_rel = 0.8, t_h = 0.3 s); the rest were tuned on the paper_table1 scenario
# (components/perception/README.md, "Table I").

camera:
  # Mounting of the depth camera on the vehicle: body frame FLU -> camera optical frame.
  translation_m: [0.1, 0.0, 0.0]  # optical centre in the body frame, m
  rpy_rad: [0.0, 0.0, 0.0]        # roll, pitch, yaw of the camera's forward axis from the body's, rad, each [-pi, pi]; +pitch looks down

pose:
  max_gap_s: 0.05   # [0.001, 1] s: widest odometry bracket a frame's pose may be interpolated across; wider -> frame dropped (pose_gap). kestrel-perception also waits at most this long for the odometry sample after a frame's stamp
  history_s: 2.0    # [0.1, 60] s: odometry kept for lookups

frame:
  max_garbage_rough_fraction: 0.5  # [0.01, 1]: a frame whose neighbouring samples jump (see projection.jump_*) more often than this is garbage and dropped
  min_pairs_for_garbage_test: 500  # [1, inf): fewer neighbouring sample pairs with returns than this: too little to judge, not tested
  time_reset_s: 1.0                # [0.001, 3600] s: a frame or odometry stamp this far backwards (restarted sim/replay) resets tracks, references and odometry; smaller steps back are dropped

projection:
  pixel_stride: 2      # [1, 16]: back-project every n-th pixel in u and v (2 -> 424 x 240 samples of an 848 x 480 image)
  min_depth_m: 0.3     # [0.05, 20] m: nearer returns are ignored (the D455 minimum is about 0.4 m at 848 x 480)
  max_depth_m: 5.0     # [0.1, 65] m, > min_depth_m: farther returns are ignored (depth noise grows with the square of depth)
  jump_min_mm: 100     # [1, 10000] mm: neighbouring samples "jump" when their depths differ by more than max(this, jump_ratio * depth)
  jump_ratio: 0.1      # [0, 1]

ground:
  floor_z_m: 0.0             # [-100, 100] m: world height of the floor
  cut_height_m: 0.15         # [-1, 2] m: points lower than floor_z_m + this are ground: neither clustered, voted nor sent to the map
  floor_touch_margin_m: 0.1  # [0, 1] m: a cluster reaching down to within this of the cut stands on the floor (its extent goes down to floor_z_m)

filter:
  voxel_size_m: 0.1         # [0.01, 1] m: voxel grid edge; each voxel becomes one point, the mean of its points
  min_points_per_voxel: 2   # [1, 1000]: voxels with fewer points are speckle and dropped

cluster:
  eps_m: 0.25     # [0.01, 5] m, >= filter.voxel_size_m: DBSCAN neighbourhood radius
  min_points: 5   # [1, 1000]: DBSCAN core-point threshold (itself included); non-core points far from any core point are noise, dropped
  split_merged: true     # a dynamic track splits its predicted body out of a cluster it merged into (a walker touching a box)
  split_margin_m: 0.15   # [0, 2] m: added to the body's radius and half height when claiming points
  split_min_dynamic_share: 0.3  # [0, 1]: only a claimed part with this share of its voters voting dynamic is split off (a prediction resting on a pillar carves nothing out of it)
  split_max_lost_s: 0.5  # [0, 10] s: a track lost up to this long still claims its body (the merge is what lost it)

measurement:
  method: visibility_aware     # visibility_aware (centre corrected for the unseen back, the cut-off feet and cut-off sides) | centroid (the plain mean of the points, as the baseline)
  surface_offset_ratio: 0.785  # [0, 1]: the centre lies this many lateral half-widths behind the centroid along the view ray (pi/4: the visible half of a round body)
  occluder_margin_m: 0.25      # [0, 5] m: a surface this much nearer just beyond a cluster's silhouette hides that side of it
  reconstructed_noise_m: 0.1   # [0.0001, 10] m: sigma of a centre coordinate placed from a free edge and the track's size
  unobserved_noise_m: 1.0      # [0.0001, 100] m: sigma of a centre coordinate with no free edge (the filter coasts there)

tracking:
  association: propagated      # propagated (paper: to the KF-propagated centres) | previous_frame (the baseline: to the previous frame's clusters, no lost tracks)
  gate_m: 0.6                  # [0.01, 10] m: largest distance between a cluster's centre and a track's propagated centre to associate them
  gate_growth_mps: 1.0         # [0, 10] m/s: a lost track's gate around its prediction grows by this per second lost
  max_speed_mps: 2.5           # [0, 50] m/s: a lost track may also be re-acquired this fast from where it was last seen (it turned while hidden); no track is faster (its velocity is capped)
  doubt_after_lost_s: 0.2      # [0, 10] s: a track found again after being lost this long must earn its dynamic class again (it may have been found on something else)
  size_gate_ratio: 0.5         # [0, 10]: a track whose size is known takes no cluster whose radius or half height differs from its own by more than this share + size_gate_margin_m (a cut-off cluster may be smaller); 0: no size gate
  size_gate_margin_m: 0.15     # [0, 5] m
  lost_timeout_s: 1.0          # [0, 10] s: t_d, a track unseen for longer is dropped
  history_s: 1.0               # [0, 10] s: footprints kept in a track's history H (the map Re-Frees them once it is dynamic)
  accel_noise_mps2: 0.5        # [0.001, 100] m/s^2: horizontal white-noise acceleration of the conservative constant-velocity model
  vertical_accel_noise_mps2: 0.2  # [0.001, 100] m/s^2: the same vertically (what walks stays on the floor)
  measurement_noise_m: 0.05    # [0.0001, 10] m: sigma of a measured centre seen whole, per axis
  min_hits_for_prior: 5        # [1, 1000]: a track seen this many times ...
  min_whole_views: 3           # [0, 1000]: ... and this many times whole (nothing cut off) knows its size: it lends it to a cluster cut off by the border or an occluder, and takes no cluster of another size
  motion_gate_speed_mps: 0.5   # [0, 50] m/s: a lost track faster than this is not found again on a cluster whose points vote static (under 10 % of at least 20 voters); 0: off
  initial_velocity_sigma_mps: 1.0  # [0.001, 100] m/s: sigma of a new track's (zero) velocity
  manoeuvre_accel_mps2: 4.0    # [0, 1000] m/s^2: horizontal white acceleration of the second, manoeuvre model of the IMM (turns, stops, bounces); 0: the conservative model alone
  manoeuvre_rate_per_s: 0.5    # [0, 100] 1/s: rate of switching into the manoeuvre model
  manoeuvre_end_rate_per_s: 4.0  # [0, 100] 1/s: rate of switching back
  size_noise_m_per_sqrt_s: 0.05    # [0, 10] m/sqrt(s): random walk of the size (radius, half height)
  size_measurement_noise_m: 0.05   # [0.0001, 10] m: sigma of a measured size

classify:
  enabled: true                 # false: no classification, every track stays unknown (the baseline)
  reference_delay_s: 0.3        # [0.01, 5] s: delta (= xi), age of the reference frame voted against
  reference_tolerance_s: 0.05   # [0, 5] s, < reference_delay_s: the nearest buffered frame to t - delta must be this close, else no vote this frame
  dynamic_speed_mps: 0.2        # [0.001, 10] m/s: v_d, a point whose nearest reference point is farther than v_d * delta votes dynamic
  votes_abs: 300                # [1, inf): l_abs, a cluster with at least this many dynamic votes is dynamic (paper: 100; here a vote is a 0.1 m voxel, a whole walker casts ~200, and 100 let a walker merged with a pillar make the pillar dynamic)
  votes_rel: 0.5                # [0, 1]: l_rel, or with at least this share of its voters voting dynamic (paper: 0.8; a walker moving sideways at 1 m/s overlaps its old surface over ~30 % of its width, whose points vote static; static clusters stay below 5 %)
  horizon_s: 0.3                # [0, 10] s: t_h, a class is final only after every vote over this long agreed
  min_voters: 10                # [1, inf): fewer points able to vote: this frame's vote is undecided
  sticky_dynamic: true          # a track once final dynamic stays dynamic (a person who stops will walk on); false: the paper's rule, static again after t_h of static votes
  occlusion_margin_m: 0.1       # [0, 5] m: epsilon, a point this far behind the reference depth at its pixel was occluded and does not vote
  self_footprint_margin_m: 0.1  # [0, 2] m: an occluder inside the track's own footprint at t - delta (grown by this) is self-occlusion: the point still votes
  reference_stride: 1           # [1, 16]: the dense reference cloud takes every n-th pixel of the reference image
  reference_max_depth_m: 6.0    # [0.1, 65] m, >= projection.max_depth_m: depth range of the reference cloud; beyond max_depth_m so an obstacle approached at speed was still in range delta ago
  index: image                  # image (the depth image as the spatial index) | kdtree (the paper's kd-tree over the reference cloud; same votes, slower)

output:
  publish: dynamic             # dynamic (paper: dynamic tracks become ellipsoids) | all (every track, the baseline)
  inflation_m: 0.2             # [0, 5] m: r, added to every semi-axis
  heading_min_speed_mps: 0.2   # [0, 10] m/s: the ellipsoid's x axis follows the horizontal velocity above this speed
