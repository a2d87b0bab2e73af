# kestrel-sim parameters (components/sim/README.md). Every key is required; an unknown,
# missing or out-of-range key stops start-up naming it. --scenario and --seed override the first two.
scenario: crossing          # a name in config/scenarios/ or a path to a scenario file
seed: 0                    # world and motion seed; 0 = the scenario file's own seed
physics_rate_hz: 500.0     # physics, autopilot and MAVLink endpoint step rate, Hz [200, 2000]
truth_rate_hz: 30.0        # sim/truth rate, Hz [1, 200] (collisions are judged at the physics rate)
vehicle_radius_m: 0.2      # the vehicle as a sphere for collisions and clearance, m [0.01, 2]
goal_tolerance_m: 0.5      # sim/truth goal_reached within this distance of the goal, m [0.05, 10]
agents_start: offboard     # agents walk from start-up (at_start) or from the vehicle's first OFFBOARD (offboard)
link:                      # MAVLink on UDP, as PX4 SITL's offboard link
  bind_address: 0.0.0.0
  bind_port: 14580         # the autopilot listens here
  remote_host: 127.0.0.1
  remote_port: 14540       # and sends here (kestrel-fc-bridge listens)
camera:                    # the simulated D455 depth stream (kestrel::sim::DepthCamera)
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
vehicle:
  quadrotor:
    mass_kg: 1.2                    # take-off mass, kg [0.1, 100]
    thrust_to_weight: 2.2           # max collective thrust / weight [1.05, 20]
    thrust_time_constant_s: 0.03    # motor + propeller first-order lag, s [0.001, 2]
    attitude_time_constant_s: 0.08  # roll/pitch (thrust direction) lag, s [0.001, 2]
    yaw_time_constant_s: 0.15       # yaw lag, s [0.001, 5]
    max_yaw_rate_dps: 200.0         # yaw rate limit, deg/s [1, 2000] (PX4 MC_YAWRATE_MAX)
    drag_linear_n_per_mps: 0.15     # rotor drag k1, N per m/s [0, 100]
    drag_quadratic_n_per_mps2: 0.03 # airframe drag k2, N per (m/s)^2 [0, 100]
  controller:                       # PX4 mc_pos_control defaults
    position_p_xy: 0.95             # 1/s [0.01, 20] (MPC_XY_P)
    position_p_z: 1.0               # 1/s [0.01, 20] (MPC_Z_P)
    velocity_p_xy: 1.8              # 1/s [0.01, 50] (MPC_XY_VEL_P_ACC)
    velocity_i_xy: 0.4              # 1/s^2 [0, 50] (MPC_XY_VEL_I_ACC)
    velocity_d_xy: 0.2              # - [0, 5] (MPC_XY_VEL_D_ACC)
    velocity_p_z: 4.0               # 1/s [0.01, 50] (MPC_Z_VEL_P_ACC)
    velocity_i_z: 2.0               # 1/s^2 [0, 50] (MPC_Z_VEL_I_ACC)
    velocity_d_z: 0.0               # - [0, 5] (MPC_Z_VEL_D_ACC)
    max_speed_xy_mps: 12.0          # m/s [0.1, 50] (MPC_XY_VEL_MAX)
    max_speed_up_mps: 3.0           # m/s [0.1, 20] (MPC_Z_VEL_MAX_UP)
    max_speed_down_mps: 1.5         # m/s [0.1, 20] (MPC_Z_VEL_MAX_DN)
    max_accel_xy_mps2: 5.0          # m/s^2 [0.1, 50] (MPC_ACC_HOR_MAX)
    max_accel_up_mps2: 4.0          # m/s^2 [0.1, 50] (MPC_ACC_UP_MAX)
    max_accel_down_mps2: 3.0        # m/s^2 [0.1, 9.8] (MPC_ACC_DOWN_MAX)
    max_tilt_deg: 40.0              # deg [5, 80] (MPC_TILTMAX_AIR)
    thrust_min: 0.12                # normalised [0, 0.9], below the hover thrust (MPC_THR_MIN)
    thrust_max: 1.0                 # normalised [0.1, 1], above the hover thrust (MPC_THR_MAX)
    thrust_xy_margin: 0.3           # normalised [0, 0.9] (MPC_THR_XY_MARG)
  autopilot:
    takeoff_altitude_m: 2.5         # NAV_TAKEOFF without altitude, m above home [0.2, 500] (MIS_TAKEOFF_ALT)
    takeoff_min_altitude_m: 0.5     # lower takeoff targets are raised to this, m [0.1, 50]
    takeoff_speed_mps: 1.5          # climb speed in AUTO.TAKEOFF, m/s [0.1, 10] (MPC_TKO_SPEED)
    takeoff_acceptance_m: 0.1       # takeoff done this close to the target, m [0.01, 2]
    land_speed_mps: 0.7             # descent speed in AUTO.LAND, m/s [0.1, 5] (MPC_LAND_SPEED)
    land_detect_time_s: 0.5         # on the ground this long = landed, s [0.05, 10]
    disarm_after_land_s: 2.0        # auto-disarm after landing, s [0.1, 60] (COM_DISARM_LAND)
    disarm_preflight_s: 10.0        # auto-disarm if armed and never airborne, s [0.5, 600] (COM_DISARM_PRFLT)
    offboard_loss_timeout_s: 0.5    # setpoint gap that loses OFFBOARD, s [0.05, 10]: stream must beat 2 Hz
    offboard_min_setpoints: 5       # setpoints, each within the timeout of the last, before OFFBOARD [1, 100]
  battery:
    cells: 4                        # series cells [1, 14]
    capacity_mah: 2200.0            # mAh [10, 100000]
    cell_full_v: 4.2                # V per cell when full [3.0, 4.4]
    cell_empty_v: 3.5               # V per cell when empty [2.5, 4.2], below cell_full_v
    internal_resistance_ohm: 0.02   # whole pack, ohm [0, 1]
    hover_current_a: 14.0           # motor current at hover thrust, A [0.1, 500]
    idle_current_a: 0.8             # avionics and companion computer, A [0, 50]
    initial_remaining: 1.0          # charge at boot, fraction [0, 1]
    low_remaining: 0.15             # below: arming refused, fraction [0, 0.9] (BAT_LOW_THR)
    critical_remaining: 0.07        # below: warning, battery unhealthy, fraction [0, 0.9] (BAT_CRIT_THR)
  mavlink:
    system_id: 1                    # our MAVLink system id [1, 254] (MAV_SYS_ID)
    component_id: 1                 # our component id [1, 254] (autopilot 1)
    state_rate_hz: 100.0            # ODOMETRY, LOCAL_POSITION_NED, ATTITUDE_QUATERNION, Hz [1, 500]
    heartbeat_rate_hz: 1.0          # Hz [0.2, 10]
    sys_status_rate_hz: 2.0         # Hz [0.1, 50]
    extended_sys_state_rate_hz: 5.0 # Hz [0.1, 50]
    local_origin_at_spawn: false    # true: local NED origin at the spawn point (PX4 EKF origin); false: world origin
    home_altitude_amsl_m: 0.0       # NAV_TAKEOFF param7 is AMSL; altitude above home = param7 - this, m [-500, 9000]
