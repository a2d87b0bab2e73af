# kestrel-sim parameters (components/sim/README.md).
# --scenario and --seed override the first two; scenario files (config/scenarios/) have their own format.
# Generated from the code's declarations (tools/params-sync): every key is required, unknown keys
# are refused, and each comment is the key's meaning, unit and accepted range.

scenario: crossing              # a name in config/scenarios/ or a path to a scenario file (--scenario overrides)
seed: 0                         # world and motion seed; 0 = the scenario file's own (--seed overrides); range [0, 4294967295]
physics_rate_hz: 500.0          # physics, autopilot and MAVLink endpoint step rate, Hz; range [200, 2000]
truth_rate_hz: 30.0             # sim/truth rate (collisions are judged at the physics rate), Hz; range [1, 200]
vehicle_radius_m: 0.2           # the vehicle as a sphere for collisions and clearance, m; range [0.01, 2]
goal_tolerance_m: 0.5           # sim/truth goal_reached within this distance of the scenario's goal, m; range [0.05, 10]
agents_start: offboard          # offboard: the agents stand at their t = 0 places (velocity 0) until the vehicle first enters OFFBOARD, i.e. until the stack takes control, so every flight of a seed meets the agents at the same point whatever start-up and take-off took; at_start: they walk from start-up. sim/truth carries their clock (agents_time_s, agents_moving); one of at_start, offboard

link:                           # MAVLink on UDP, as PX4 SITL's offboard link
  bind_address: "0.0.0.0"       # address the autopilot listens on
  bind_port: 14580              # the autopilot listens here; range [1, 65535]
  remote_host: "127.0.0.1"      # where it sends
  remote_port: 14540            # and sends here (kestrel-fc-bridge listens); range [1, 65535]

camera:                         # the simulated D455 depth stream (kestrel::sim::DepthCamera)
  width: 848                    # image width, px; range [1, 10000]
  height: 480                   # image height, px; range [1, 10000]
  fx_px: 426.0                  # focal length along u, px; range ≥ 0.001
  fy_px: 426.0                  # focal length along v, px; range ≥ 0.001
  cx_px: 424.0                  # principal point (pixel centres at integer coordinates), u, px
  cy_px: 240.0                  # principal point, v, px
  min_range_m: 0.4              # nearer returns read 0 (invalid), m; range [0, 65]
  max_range_m: 6.0              # farther returns read 0 (invalid), m; range [0, 65]
  rate_hz: 30.0                 # frames per second (the sim process's timer), Hz; range [0.001, 1000]
  noise:                        # stereo depth noise and dropouts (the D455's)
    enabled: true               # false: exact depths, no dropouts
    subpixel_disparity_px: 0.08 # stereo matching error; sigma(z) = z^2 * this / (fx * baseline), px; range [0, 10]
    baseline_m: 0.095           # D455 stereo baseline, m; range [0.001, 10]
    dropout_rate: 0.01          # probability that an in-range pixel reads 0 (holes); range [0, 0.999]
    seed: 1                     # noise is a function of (seed, stamp, pixel); range [0, 4294967295]
  extrinsic:                    # camera on the body (FLU): forward-looking, 10 cm ahead of the centre
    translation_m: [0.1, 0.0, 0.0] # optical centre in the body frame, m
    roll_deg: 0.0               # roll of the camera's forward axis from the body's (about body x), deg
    pitch_deg: 0.0              # pitch (about body y); +pitch looks down, deg
    yaw_deg: 0.0                # yaw (about body z), deg

vehicle:                        # the simulated quadrotor and its PX4-like flight controller (components/sim/VEHICLE.md)
  quadrotor:                    # the airframe (quadrotor.hpp)
    mass_kg: 1.2                # take-off mass, kg; range [0.1, 100]
    thrust_to_weight: 2.2       # max collective thrust / weight; range [1.05, 20]
    thrust_time_constant_s: 0.03 # motor + propeller first-order lag, s; range [0.001, 2]
    attitude_time_constant_s: 0.08 # roll/pitch (thrust direction) lag, s; range [0.001, 2]
    yaw_time_constant_s: 0.15   # yaw lag, s; range [0.001, 5]
    max_yaw_rate_dps: 200.0     # yaw rate limit (PX4 MC_YAWRATE_MAX), deg/s; range [1, 2000]
    drag_linear_n_per_mps: 0.15 # rotor drag k1, N/(m/s); range [0, 100]
    drag_quadratic_n_per_mps2: 0.03 # airframe drag k2, N/(m/s)^2; range [0, 100]
  controller:                   # PX4 mc_pos_control defaults (position_controller.hpp)
    position_p_xy: 0.95         # velocity per metre of position error (MPC_XY_P), 1/s; range [0.01, 20]
    position_p_z: 1.0           # the same vertically (MPC_Z_P), 1/s; range [0.01, 20]
    velocity_p_xy: 1.8          # acceleration per m/s of velocity error (MPC_XY_VEL_P_ACC), 1/s; range [0.01, 50]
    velocity_i_xy: 0.4          # integral gain (MPC_XY_VEL_I_ACC), 1/s^2; range [0, 50]
    velocity_d_xy: 0.2          # derivative gain, per m/s^2 of acceleration (MPC_XY_VEL_D_ACC); range [0, 5]
    velocity_p_z: 4.0           # vertical proportional gain (MPC_Z_VEL_P_ACC), 1/s; range [0.01, 50]
    velocity_i_z: 2.0           # vertical integral gain (MPC_Z_VEL_I_ACC), 1/s^2; range [0, 50]
    velocity_d_z: 0.0           # vertical derivative gain (MPC_Z_VEL_D_ACC); range [0, 5]
    max_speed_xy_mps: 12.0      # horizontal speed limit (MPC_XY_VEL_MAX), m/s; range [0.1, 50]
    max_speed_up_mps: 3.0       # climb speed limit (MPC_Z_VEL_MAX_UP), m/s; range [0.1, 20]
    max_speed_down_mps: 1.5     # descent speed limit (MPC_Z_VEL_MAX_DN), m/s; range [0.1, 20]
    max_accel_xy_mps2: 5.0      # horizontal acceleration limit (MPC_ACC_HOR_MAX), m/s^2; range [0.1, 50]
    max_accel_up_mps2: 4.0      # upward acceleration limit (MPC_ACC_UP_MAX), m/s^2; range [0.1, 50]
    max_accel_down_mps2: 3.0    # downward acceleration limit (MPC_ACC_DOWN_MAX), m/s^2; range [0.1, 9.8]
    max_tilt_deg: 40.0          # tilt limit (MPC_TILTMAX_AIR), deg; range [5, 80]
    thrust_min: 0.12            # normalised minimum thrust, below the hover thrust (MPC_THR_MIN); range [0, 0.9]
    thrust_max: 1.0             # normalised maximum thrust, above the hover thrust (MPC_THR_MAX); range [0.1, 1]
    thrust_xy_margin: 0.3       # normalised horizontal thrust kept when the vertical saturates (MPC_THR_XY_MARG); range [0, 0.9]
  autopilot:                    # what PX4's commander, navigator and land detector decide
    takeoff_altitude_m: 2.5     # NAV_TAKEOFF without altitude, above home (MIS_TAKEOFF_ALT), m; range [0.2, 500]
    takeoff_min_altitude_m: 0.5 # lower takeoff targets are raised to this, m; range [0.1, 50]
    takeoff_speed_mps: 1.5      # climb speed in AUTO.TAKEOFF (MPC_TKO_SPEED), m/s; range [0.1, 10]
    takeoff_acceptance_m: 0.1   # takeoff done this close to the target, m; range [0.01, 2]
    land_speed_mps: 0.7         # descent speed in AUTO.LAND (MPC_LAND_SPEED), m/s; range [0.1, 5]
    land_detect_time_s: 0.5     # on the ground this long = landed, s; range [0.05, 10]
    disarm_after_land_s: 2.0    # auto-disarm after landing (COM_DISARM_LAND), s; range [0.1, 60]
    disarm_preflight_s: 10.0    # auto-disarm if armed and never airborne (COM_DISARM_PRFLT), s; range [0.5, 600]
    offboard_loss_timeout_s: 0.5 # setpoint gap that loses OFFBOARD: the stream must beat 2 Hz, s; range [0.05, 10]
    offboard_min_setpoints: 5   # setpoints, each within the timeout of the last, before OFFBOARD; range [1, 100]
  battery:                      # the flight battery behind SYS_STATUS (vehicle_battery.hpp)
    cells: 4                    # series cells; range [1, 14]
    capacity_mah: 2200.0        # capacity, mAh; range [10, 100000]
    cell_full_v: 4.2            # per cell when full, V; range [3, 4.4]
    cell_empty_v: 3.5           # per cell when empty, V; range [2.5, 4.2]
    internal_resistance_ohm: 0.02 # internal resistance of the whole pack, ohm; range [0, 1]
    hover_current_a: 14.0       # motor current at hover thrust, A; range [0.1, 500]
    idle_current_a: 0.8         # avionics and companion computer, A; range [0, 50]
    initial_remaining: 1.0      # charge at boot, a fraction of the capacity; range [0, 1]
    low_remaining: 0.15         # below this fraction arming is refused (BAT_LOW_THR); range [0, 0.9]
    critical_remaining: 0.07    # below this fraction: a warning, battery unhealthy (BAT_CRIT_THR); range [0, 0.9]
  mavlink:                      # the MAVLink side (fc_endpoint.hpp)
    system_id: 1                # our MAVLink system id (MAV_SYS_ID); range [1, 254]
    component_id: 1             # our component id (autopilot 1); range [1, 254]
    state_rate_hz: 100.0        # ODOMETRY, LOCAL_POSITION_NED, ATTITUDE_QUATERNION, Hz; range [1, 500]
    heartbeat_rate_hz: 1.0      # HEARTBEAT, Hz; range [0.2, 10]
    sys_status_rate_hz: 2.0     # SYS_STATUS, Hz; range [0.1, 50]
    extended_sys_state_rate_hz: 5.0 # EXTENDED_SYS_STATE, Hz; range [0.1, 50]
    local_origin_at_spawn: false # true: local NED origin at the spawn point (PX4 EKF origin); false: world origin
    home_altitude_amsl_m: 0.0   # NAV_TAKEOFF param7 is AMSL; altitude above home = param7 - this, m; range [-500, 9000]
