# kestrel-perception: occlusion-aware dynamic perception (paper §III).
# Units: metres, seconds, m/s, radians; depth images are millimetres. Defaults are the paper's §V
# values where it gives them (xi = delta = 0.3 s, v_d = 0.2 m/s, t_h = 0.3 s); the rest were tuned on
# the paper_table1 scenario (components/perception/README.md, "Table I").
# Generated from the code's declarations (tools/params-sync): every key is required, unknown keys
# are refused, and each comment is the key's meaning, unit and accepted range.

camera:                         # mounting of the depth camera on the vehicle: body frame FLU -> camera optical frame
  translation_m: [0.1, 0.0, 0.0] # optical centre in the body frame, m
  rpy_rad: [0.0, 0.0, 0.0]      # roll, pitch, yaw of the camera's forward axis from the body's; +pitch looks down, rad; range each in [-3.14159, 3.14159]

pose:
  max_gap_s: 0.05               # widest odometry bracket a frame's pose may be interpolated across; wider -> frame dropped (pose_gap). kestrel-perception also waits at most this long for the odometry sample after a frame's stamp, s; range [0.001, 1]
  history_s: 2.0                # odometry kept for lookups, s; range [0.1, 60]

frame:
  max_garbage_rough_fraction: 0.5 # a frame whose neighbouring samples jump (see projection.jump_*) more often than this is garbage and dropped; range [0.01, 1]
  min_pairs_for_garbage_test: 500 # fewer neighbouring sample pairs with returns than this: too little to judge, not tested; range ≥ 1
  time_reset_s: 1.0             # a frame or odometry stamp this far backwards (restarted sim/replay) resets tracks, references and odometry; smaller steps back are dropped, s; range [0.001, 3600]

projection:
  pixel_stride: 2               # back-project every n-th pixel in u and v (2 -> 424 x 240 samples of an 848 x 480 image); range [1, 16]
  min_depth_m: 0.3              # nearer returns are ignored (the D455 minimum is about 0.4 m at 848 x 480), m; range [0.05, 20]
  max_depth_m: 5.0              # farther returns are ignored (depth noise grows with the square of depth), m; range [0.1, 65]
  jump_min_mm: 100              # neighbouring samples "jump" when their depths differ by more than max(this, jump_ratio * depth), mm; range [1, 10000]
  jump_ratio: 0.1               # see projection.jump_min_mm; range [0, 1]

ground:
  floor_z_m: 0.0                # world height of the floor, m; range [-100, 100]
  cut_height_m: 0.15            # points lower than floor_z_m + this are ground: neither clustered, voted nor sent to the map, m; range [-1, 2]
  floor_touch_margin_m: 0.1     # a cluster reaching down to within this of the cut stands on the floor (its extent goes down to floor_z_m), m; range [0, 1]

filter:
  voxel_size_m: 0.1             # voxel grid edge; each voxel becomes one point, the mean of its points, m; range [0.01, 1]
  min_points_per_voxel: 2       # voxels with fewer points are speckle and dropped; range [1, 1000]

cluster:
  eps_m: 0.25                   # DBSCAN neighbourhood radius, m; range [0.01, 5]
  min_points: 5                 # DBSCAN core-point threshold (itself included); non-core points far from any core point are noise, dropped; range [1, 1000]
  split_merged: true            # a dynamic track splits its predicted body out of a cluster it merged into (a walker touching a box)
  split_margin_m: 0.15          # added to the body's radius and half height when claiming points, m; range [0, 2]
  split_min_dynamic_share: 0.3  # only a claimed part with this share of its voters voting dynamic is split off (a prediction resting on a pillar carves nothing out of it); range [0, 1]
  split_max_lost_s: 0.5         # a track lost up to this long still claims its body (the merge is what lost it), s; range [0, 10]

measurement:
  method: visibility_aware      # visibility_aware: the centre corrected for the unseen back, the cut-off feet and cut-off sides; centroid: the plain mean of the points, as the baseline; one of visibility_aware, centroid
  surface_offset_ratio: 0.785   # the centre lies this many lateral half-widths behind the centroid along the view ray (pi/4: the visible half of a round body); range [0, 1]
  occluder_margin_m: 0.25       # a surface this much nearer just beyond a cluster's silhouette hides that side of it, m; range [0, 5]
  reconstructed_noise_m: 0.1    # sigma of a centre coordinate placed from a free edge and the track's size, m; range [0.0001, 10]
  unobserved_noise_m: 1.0       # sigma of a centre coordinate with no free edge (the filter coasts there), m; range [0.0001, 100]

tracking:
  association: propagated       # propagated (paper: to the KF-propagated centres); previous_frame (the baseline: to the previous frame's clusters, no lost tracks); one of propagated, previous_frame
  gate_m: 0.6                   # largest distance between a cluster's centre and a track's propagated centre to associate them, m; range [0.01, 10]
  gate_growth_mps: 1.0          # a lost track's gate around its prediction grows by this per second lost, m/s; range [0, 10]
  max_speed_mps: 2.5            # a lost track may also be re-acquired this fast from where it was last seen (it turned while hidden); no track is faster (its velocity is capped), m/s; range [0, 50]
  doubt_after_lost_s: 0.2       # a track found again after being lost this long must earn its dynamic class again (it may have been found on something else), s; range [0, 10]
  size_gate_ratio: 0.5          # a track whose size is known takes no cluster whose radius or half height differs from its own by more than this share + size_gate_margin_m (a cut-off cluster may be smaller); 0: no size gate; range [0, 10]
  size_gate_margin_m: 0.15      # see tracking.size_gate_ratio, m; range [0, 5]
  lost_timeout_s: 1.0           # t_d, a track unseen for longer is dropped, s; range [0, 10]
  history_s: 1.0                # footprints kept in a track's history H (the map Re-Frees them once it is dynamic), s; range [0, 10]
  accel_noise_mps2: 0.5         # horizontal white-noise acceleration of the conservative constant-velocity model, m/s^2; range [0.001, 100]
  vertical_accel_noise_mps2: 0.2 # the same vertically (what walks stays on the floor), m/s^2; range [0.001, 100]
  measurement_noise_m: 0.05     # sigma of a measured centre seen whole, per axis, m; range [0.0001, 10]
  min_hits_for_prior: 5         # a track seen this many times ...; range [1, 1000]
  min_whole_views: 3            # ... and this many times whole (nothing cut off) knows its size: it lends it to a cluster cut off by the border or an occluder, and takes no cluster of another size; range [0, 1000]
  motion_gate_speed_mps: 0.5    # a lost track faster than this is not found again on a cluster whose points vote static (under 10 % of at least 20 voters); 0: off, m/s; range [0, 50]
  initial_velocity_sigma_mps: 1.0 # sigma of a new track's (zero) velocity, m/s; range [0.001, 100]
  manoeuvre_accel_mps2: 4.0     # horizontal white acceleration of the second, manoeuvre model of the IMM (turns, stops, bounces); 0: the conservative model alone, m/s^2; range [0, 1000]
  manoeuvre_rate_per_s: 0.5     # rate of switching into the manoeuvre model, 1/s; range [0, 100]
  manoeuvre_end_rate_per_s: 4.0 # rate of switching back, 1/s; range [0, 100]
  size_noise_m_per_sqrt_s: 0.05 # random walk of the size (radius, half height), m/sqrt(s); range [0, 10]
  size_measurement_noise_m: 0.05 # sigma of a measured size, m; range [0.0001, 10]

classify:
  enabled: true                 # false: no classification, every track stays unknown (the baseline)
  reference_delay_s: 0.3        # delta (= xi), age of the reference frame voted against, s; range [0.01, 5]
  reference_tolerance_s: 0.05   # the nearest buffered frame to t - delta must be this close, else no vote this frame, s; range [0, 5]
  dynamic_speed_mps: 0.2        # v_d, a point whose nearest reference point is farther than v_d * delta votes dynamic, m/s; range [0.001, 10]
  votes_abs: 300                # l_abs, a cluster with at least this many dynamic votes is dynamic (paper: 100; here a vote is a 0.1 m voxel, a whole walker casts ~200, and 100 let a walker merged with a pillar make the pillar dynamic); range ≥ 1
  votes_rel: 0.5                # l_rel, or with at least this share of its voters voting dynamic (paper: 0.8; a walker moving sideways at 1 m/s overlaps its old surface over ~30 % of its width, whose points vote static; static clusters stay below 5 %); range [0, 1]
  horizon_s: 0.3                # t_h, a class is final only after every vote over this long agreed, s; range [0, 10]
  min_voters: 10                # fewer points able to vote: this frame's vote is undecided; range ≥ 1
  sticky_dynamic: true          # a track once final dynamic stays dynamic (a person who stops will walk on); false: the paper's rule, static again after t_h of static votes
  occlusion_margin_m: 0.1       # epsilon, a point this far behind the reference depth at its pixel was occluded and does not vote, m; range [0, 5]
  self_footprint_margin_m: 0.1  # an occluder inside the track's own footprint at t - delta (grown by this) is self-occlusion: the point still votes, m; range [0, 2]
  reference_stride: 1           # the dense reference cloud takes every n-th pixel of the reference image; range [1, 16]
  reference_max_depth_m: 6.0    # depth range of the reference cloud; beyond max_depth_m so an obstacle approached at speed was still in range delta ago, m; range [0.1, 65]
  index: image                  # image: the depth image as the spatial index; kdtree: the paper's kd-tree over the reference cloud (same votes, slower); one of image, kdtree

output:
  publish: dynamic              # dynamic (paper: dynamic tracks become ellipsoids); all (every track, the baseline); one of dynamic, all
  inflation_m: 0.2              # r, added to every semi-axis, m; range [0, 5]
  heading_min_speed_mps: 0.2    # the ellipsoid's x axis follows the horizontal velocity above this speed, m/s; range [0, 10]
