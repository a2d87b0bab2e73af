# The simulated RealSense D455 depth stream (kestrel::sim::DepthCamera; components/sim/README.md).
# Intrinsics of the 848x480 depth profile: about 87 x 58 degrees.
width: 848                  # px
height: 480                 # px
fx_px: 426.0                # focal length, px
fy_px: 426.0
cx_px: 424.0                # principal point, px (pixel centres at integer coordinates)
cy_px: 240.0
min_range_m: 0.4            # nearer returns read 0 (invalid)
max_range_m: 6.0            # farther returns read 0 (invalid)
rate_hz: 30.0               # frames per second (the sim process's timer)
noise:
  enabled: true
  subpixel_disparity_px: 0.08   # stereo matching error; sigma(z) = z^2 * this / (fx * baseline)
  baseline_m: 0.095             # D455 stereo baseline
  dropout_rate: 0.01            # probability that an in-range pixel reads 0 (holes)
  seed: 1                       # noise is a function of (seed, stamp, pixel)
extrinsic:                  # camera on the body (FLU): forward-looking, 10 cm ahead of the centre
  translation_m: [0.1, 0.0, 0.0]
  roll_deg: 0.0
  pitch_deg: 0.0
  yaw_deg: 0.0
