# kestrel-capture: depth for the stack, from a RealSense D455 or from a recorded folder.
# Every key is required; an unknown or ill-typed key stops start-up naming this file and the key.
# Units: metres, seconds, millimetres for depth, pixels for intrinsics. [a, b] is the accepted range.
# components/capture/README.md explains each part; --record-dir DIR (a flag, not a key) records.

backend: replay                      # replay | realsense (realsense needs a build with librealsense2)
frame_id: camera_depth_optical_frame # header.frame_id of the image and camera_info (the optical frame)

replay:
  path: ""               # the folder to play: TUM RGB-D / Bonn layout, or a folder written by --record-dir
  format: auto           # auto (depth.txt -> tum, kestrel_depth.yaml -> kestrel) | tum | kestrel
  pacing: recorded       # recorded: at the recorded pace times rate_factor | stepped: one frame per line on stdin
  rate_factor: 1.0       # [0.01, 100]: 2 plays twice as fast
  loop: false            # start again after the last frame
  stamps: recorded       # recorded: the file's stamps, exactly (a loop repeats them) | shifted: now + recorded offset / rate_factor
  at_end: exit           # exit (0.5 s after the last frame, exit 0) | idle (keeps running, publishing nothing)
  wait_for_subscriber_s: 0.0  # [0, 600] s: hold playback until every published topic (image, camera_info, odometry) has a subscriber (then 0.5 s for them to match back), at most this long; 0: start at once
  tum:
    depth_units_per_metre: 5000  # [1, 1e6]: TUM RGB-D and Bonn store 5000 per metre; converted to mm
    camera:              # TUM folders carry no intrinsics. Defaults: TUM's "ROS default" set for its pre-registered
      width: 640         #   depth (fx = fy = 525, cx = 319.5, cy = 239.5). Another dataset: its own numbers. [1, 10000] px
      height: 480
      fx: 525.0          # px
      fy: 525.0          # px
      cx: 319.5          # px
      cy: 239.5          # px
      distortion: [0.0, 0.0, 0.0, 0.0, 0.0]  # plumb_bob k1 k2 t1 t2 k3, carried into camera_info
  odometry:
    publish: false       # publish the trajectory (tum: groundtruth.txt, kestrel: odometry.csv) as vehicle/odometry
    lead_s: 0.1          # [0, 1] s: each pose goes out this long before its due time, so a frame's pose bracket is there when it arrives
    world: dataset       # tum: dataset (world = the motion-capture frame) | first_body (world = body frame of the first pose, lifted by first_body_height_m)
    first_body_height_m: 0.0  # [-100, 100] m: height of the first pose above the world origin (first_body only)
    camera_mount:        # tum: T_body_camera, the SAME numbers as config/perception.yaml camera: (body FLU -> camera optical)
      translation_m: [0.1, 0.0, 0.0]  # each [-10, 10] m
      rpy_rad: [0.0, 0.0, 0.0]        # roll, pitch, yaw of the camera's forward axis from the body's, each [-pi, pi]
    tracked_to_camera:   # tum: the depth camera's optical frame in the tracked frame; TUM tracks the camera itself: identity.
      translation_m: [0.0, 0.0, 0.0]  # A dataset that tracks a marker body gives the marker -> camera transform here.
      quaternion_xyzw: [0.0, 0.0, 0.0, 1.0]

realsense:
  serial: ""             # the camera's serial number (rs-enumerate-devices); empty: the first D400 found
  width: 848             # px: Z16 stream; 848x480 is the D455's best depth resolution
  height: 480
  fps: 30                # 5 | 15 | 30 | 60 | 90
  frame_timeout_s: 1.0   # [0.05, 60] s without a frame: the stream has stalled -> reconnect
  reconnect:
    initial_backoff_s: 0.5  # [0.01, 600] s: first wait before reconnecting; doubles per failed attempt
    max_backoff_s: 8.0      # [0.01, 600] s, >= initial_backoff_s
  global_time: true      # librealsense maps the device clock onto the system clock (RS2_OPTION_GLOBAL_TIME_ENABLED)
  emitter:
    mode: laser          # off | laser | laser_auto: the IR projector (texture for stereo on plain walls)
    laser_power_mw: 150  # [0, 360] mW
  exposure:
    auto: true           # auto exposure; false uses exposure_us and gain
    exposure_us: 8500    # [1, 200000] µs (manual): short exposures blur less at speed
    gain: 16             # [16, 248] (manual)
  filters:               # Intel's order: decimation -> depth-to-disparity -> spatial -> temporal -> disparity-to-depth -> hole filling
    decimation:
      enabled: false
      magnitude: 2       # [2, 8]: the image shrinks by this factor per axis (median of each block); intrinsics follow
    disparity_transform:
      enabled: true      # run spatial/temporal in disparity (only when one of them is on)
    spatial:
      enabled: false
      magnitude: 2       # [1, 5] iterations
      smooth_alpha: 0.5  # [0.25, 1]
      smooth_delta: 20   # [1, 50] disparity steps: an edge above this is kept
      hole_fill: 0       # [0, 5]: 0 none, 1 2 px, 2 4 px, 3 8 px, 4 16 px, 5 unlimited
    temporal:
      enabled: false     # smooths over frames: it also smears moving people (README, "Recommended settings")
      smooth_alpha: 0.4  # [0, 1]
      smooth_delta: 20   # [1, 100]
      persistence: 3     # [0, 8]: 3 = valid in 2 of the last 4 frames
    hole_filling:
      enabled: false
      mode: 1            # 0 fill from left, 1 farthest from around, 2 nearest from around

record:                  # --record-dir DIR
  png_compression: 1     # [0, 9]: 0 fastest/largest, 9 smallest/slowest (lossless either way)
  queue_frames: 30       # [1, 1000]: frames waiting for the writer; a full queue drops (counted) instead of delaying the stream
