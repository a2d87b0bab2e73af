# kestrel-capture: depth for the stack, from a RealSense D455 or from a recorded folder.
# Units: metres, seconds, millimetres for depth, pixels for intrinsics.
# components/capture/README.md explains each part; --record-dir DIR (a flag, not a key) records.
# Generated from the code's declarations (tools/params-sync): every key is required, unknown keys
# are refused, and each comment is the key's meaning, unit and accepted range.

backend: replay                 # where depth comes from (realsense needs a build with librealsense2); one of replay, realsense
frame_id: camera_depth_optical_frame # header.frame_id of the image and camera_info (the optical frame)

replay:
  path: ""                      # what to play: an MCAP recording (kestrel record, a flight's flight.mcap), a TUM RGB-D / Bonn folder, or a folder written by --record-dir
  format: auto                  # the layout; auto: an MCAP file -> mcap, depth.txt -> tum, kestrel_depth.yaml -> kestrel; one of auto, tum, kestrel, mcap
  pacing: recorded              # recorded: at the recorded pace times rate_factor; stepped: one frame per line on stdin; one of recorded, stepped
  rate_factor: 1.0              # 2 plays twice as fast; range [0.01, 100]
  loop: false                   # start again after the last frame
  stamps: recorded              # recorded: the file's stamps, exactly (a loop repeats them); shifted: now + recorded offset / rate_factor; one of recorded, shifted
  at_end: exit                  # exit (0.5 s after the last frame, exit 0) or idle (keeps running, publishing nothing); one of exit, idle
  wait_for_subscriber_s: 0.0    # hold playback until every published topic (image, camera_info, odometry) has a subscriber (then 0.5 s for them to match back), at most this long; 0: start at once, s; range [0, 600]
  tum:
    depth_units_per_metre: 5000.0 # TUM RGB-D and Bonn store 5000 per metre; converted to mm; range [1, 1000000]
    camera:                     # TUM folders carry no intrinsics. Defaults: TUM's "ROS default" set for its pre-registered depth (fx = fy = 525, cx = 319.5, cy = 239.5). Another dataset: its own numbers
      width: 640                # image width; must match the PNGs, px; range [1, 10000]
      height: 480               # image height; must match the PNGs, px; range [1, 10000]
      fx: 525.0                 # focal length along x, px; range [0.001, 1000000]
      fy: 525.0                 # focal length along y, px; range [0.001, 1000000]
      cx: 319.5                 # principal point, x, px; range [-100000, 100000]
      cy: 239.5                 # principal point, y, px; range [-100000, 100000]
      distortion: [0.0, 0.0, 0.0, 0.0, 0.0] # plumb_bob k1 k2 t1 t2 k3, carried into camera_info
  odometry:
    publish: false              # publish the trajectory (tum: groundtruth.txt, kestrel: odometry.csv, mcap: vehicle/odometry) as vehicle/odometry
    lead_s: 0.1                 # each pose goes out this long before its due time, so a frame's pose bracket is there when it arrives, s; range [0, 1]
    world: dataset              # tum: dataset (world = the motion-capture frame) or first_body (world = body frame of the first pose, lifted by first_body_height_m); one of dataset, first_body
    first_body_height_m: 0.0    # height of the first pose above the world origin (first_body only), m; range [-100, 100]
    camera_mount:               # tum: T_body_camera, the SAME numbers as config/perception.yaml camera: (body FLU -> camera optical)
      translation_m: [0.1, 0.0, 0.0] # optical centre in the body frame, m; range each in [-10, 10]
      rpy_rad: [0.0, 0.0, 0.0]  # roll, pitch, yaw of the camera's forward axis from the body's, rad; range each in [-3.14159, 3.14159]
    tracked_to_camera:          # tum: the depth camera's optical frame in the tracked frame; TUM tracks the camera itself: identity. A dataset that tracks a marker body gives the marker -> camera transform here
      translation_m: [0.0, 0.0, 0.0] # the camera's position in the tracked frame, m
      quaternion_xyzw: [0.0, 0.0, 0.0, 1.0] # the camera's orientation in the tracked frame, x, y, z, w

realsense:
  serial: ""                    # the camera's serial number (rs-enumerate-devices); empty: the first D400 found
  width: 848                    # Z16 stream; 848x480 is the D455's best depth resolution, px; range [1, 4096]
  height: 480                   # Z16 stream, px; range [1, 4096]
  fps: 30                       # frames per second: 5, 15, 30, 60 or 90; range [1, 300]
  frame_timeout_s: 1.0          # without a frame this long the stream has stalled -> reconnect, s; range [0.05, 60]
  reconnect:
    initial_backoff_s: 0.5      # first wait before reconnecting; doubles per failed attempt, s; range [0.01, 600]
    max_backoff_s: 8.0          # longest wait, >= initial_backoff_s, s; range [0.01, 600]
  global_time: true             # librealsense maps the device clock onto the system clock (RS2_OPTION_GLOBAL_TIME_ENABLED)
  emitter:
    mode: laser                 # the IR projector (texture for stereo on plain walls); one of off, laser, laser_auto
    laser_power_mw: 150.0       # laser power, mW; range [0, 360]
  exposure:
    auto: true                  # auto exposure; false uses exposure_us and gain
    exposure_us: 8500.0         # manual exposure: short exposures blur less at speed, µs; range [1, 200000]
    gain: 16.0                  # manual gain; range [16, 248]
  filters:                      # Intel's order: decimation -> depth-to-disparity -> spatial -> temporal -> disparity-to-depth -> hole filling
    decimation:
      enabled: false            # shrink the image (below)
      magnitude: 2              # the image shrinks by this factor per axis (median of each block); intrinsics follow; range [2, 8]
    disparity_transform:
      enabled: true             # run spatial/temporal in disparity (only when one of them is on)
    spatial:
      enabled: false            # Intel's edge-preserving spatial smoothing
      magnitude: 2              # iterations; range [1, 5]
      smooth_alpha: 0.5         # alpha of the smoothing (1: none); range [0.25, 1]
      smooth_delta: 20.0        # disparity steps: an edge above this is kept; range [1, 50]
      hole_fill: 0              # 0 none, 1 2 px, 2 4 px, 3 8 px, 4 16 px, 5 unlimited; range [0, 5]
    temporal:
      enabled: false            # smooths over frames: it also smears moving people (README, "Recommended settings")
      smooth_alpha: 0.4         # alpha of the average over frames (1: none); range [0, 1]
      smooth_delta: 20.0        # disparity steps: a change above this is an edge, not smoothed; range [1, 100]
      persistence: 3            # which missing pixels keep their last value: 3 = valid in 2 of the last 4 frames; range [0, 8]
    hole_filling:
      enabled: false            # fill the holes left
      mode: 1                   # 0 fill from left, 1 farthest from around, 2 nearest from around; range [0, 2]

record:                         # how --record-dir DIR records
  png_compression: 1            # 0 fastest/largest, 9 smallest/slowest (lossless either way); range [0, 9]
  queue_frames: 30              # frames waiting for the writer; a full queue drops (counted) instead of delaying the stream; range [1, 1000]
