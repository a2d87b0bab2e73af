# kestrel-fc-bridge parameters (components/fc_bridge/README.md explains the behaviour).
# SI units; "range" is what the loader accepts.
# Defaults: PX4 SITL's offboard link on this host (PX4 listens on UDP 14580 and sends to 14540).
# Generated from the code's declarations (tools/params-sync): every key is required, unknown keys
# are refused, and each comment is the key's meaning, unit and accepted range.

autopilot: px4                  # flight-controller firmware: px4 (flown in OFFBOARD) or ardupilot (ArduCopter, flown in GUIDED); one of px4, ardupilot

link:                           # the MAVLink link to the flight controller
  type: udp                     # which of the links below is used; one of udp, serial
  udp:
    bind_address: "0.0.0.0"     # local IPv4 address (or host name) to listen on
    bind_port: 14540            # local UDP port (0: any free port); PX4 SITL sends to 14540; range [0, 65535]
    remote_host: "127.0.0.1"    # where to send; "" = reply to whoever sent the last datagram
    remote_port: 14580          # remote UDP port, 1..65535 when remote_host is set (PX4 SITL listens on 14580); range [0, 65535]
  serial:
    device: /dev/ttyTHS1        # serial device (Jetson UART; /dev/ttyACM0 for USB, /dev/ttyUSB0 for FTDI)
    baud: 921600                # one of 9600 ... 4000000 (57600 for SiK radios); must match the FC's SERx_BAUD; range [1, 4000000]
    write_timeout_s: 0.05       # a frame not written within this is dropped and counted, s; range [0.001, 1]
    reopen_interval_s: 1.0      # a dead device (unplugged, hang-up) is reopened this often, s; range [0.1, 60]

mavlink:                        # our MAVLink identity, the flight controller's, and the link's timing
  system_id: 1                  # our MAVLink system id: the vehicle's (same as the FC); range [1, 255]
  component_id: 191             # our component id: MAV_COMP_ID_ONBOARD_COMPUTER = 191; range [1, 255]
  fc_system_id: 1               # the flight controller's system id (PX4 MAV_SYS_ID, ArduPilot SYSID_THISMAV); range [1, 255]
  fc_component_id: 1            # its autopilot component (MAV_COMP_ID_AUTOPILOT1 = 1); range [1, 255]
  heartbeat_period_s: 1.0       # our HEARTBEAT (as an onboard controller) period, s; range [0.1, 10]
  link_timeout_s: 0.5           # no frame from the FC for this long: link down, s; range [0.05, 60]
  heartbeat_timeout_s: 3.0      # no FC HEARTBEAT for this long: link down, s; range [0.05, 60]
  request_streams: true         # at each link-up ask (MAV_CMD_SET_MESSAGE_INTERVAL) for ODOMETRY (PX4) or LOCAL_POSITION_NED + ATTITUDE_QUATERNION (ArduPilot) at odometry_rate_hz, EXTENDED_SYS_STATE at 5 Hz
  odometry_rate_hz: 100.0       # the odometry rate requested, Hz; range [1, 500]
  reenter_control_after_link_loss: true # the FC fell back to its own hold (PX4 AUTO.LOITER, ArduCopter LOITER/BRAKE) during a link loss: switch it back to OFFBOARD/GUIDED and hold

commands:                       # COMMAND_LONG retries
  retry_interval_s: 0.5         # a COMMAND_LONG without COMMAND_ACK is resent after this, s; range [0.01, 10]
  max_attempts: 3               # sends before a command times out (result TIMEOUT); range [1, 20]
  in_progress_timeout_s: 10.0   # longest wait after an IN_PROGRESS ack, s; range [0.1, 120]

odometry:                       # the FC's odometry and its clock
  timeout_s: 0.25               # no odometry for this long while flying: odometry-stale failsafe, s; range [0.01, 10]
  odometry_absent_after_s: 0.5  # no ODOMETRY (331) for this long: use LOCAL_POSITION_NED + ATTITUDE_QUATERNION, s; range [0.01, 59]
  max_attitude_age_s: 0.1       # attitude further than this from a LOCAL_POSITION_NED (FC clock) is not combined, s; range [0.001, 9]
  clock_window_s: 2.0           # the FC-to-system clock offset is the smallest (reception - FC time) of this window, s; range [0.01, 600]
  clock_reset_threshold_s: 0.5  # a message this much later than the estimate restarts the clock map, s; range [0.001, 3600]

setpoints:                      # the setpoint stream
  rate_hz: 50.0                 # SET_POSITION_TARGET_LOCAL_NED rate (50; up to 100), Hz; range [10, 200]
  realtime_priority: 0          # setpoint thread: 0 = normal scheduling, 1..99 = SCHED_FIFO priority (needs CAP_SYS_NICE); range [0, 99]
  send_yaw_rate: true           # also send the yaw-rate feed-forward (false: yaw only)
  send_on_new_trajectory: true  # a trajectory that starts at once is sampled and sent at once, between ticks
  px4_prestream_s: 1.2          # PX4: setpoints stream this long over a live link before OFFBOARD is requested, s; range [0, 10]
  brake_deceleration_mps2: 2.0  # deceleration of every brake-to-a-stop, m/s^2; range [0.1, 20]
  max_jump_m: 0.5               # a new trajectory farther than this from the current setpoint at its start is refused, m; range [0.01, 100]
  max_velocity_jump_mps: 1.0    # likewise for its velocity, m/s; range [0.01, 100]

yaw:                            # the heading of the setpoints
  mode: trajectory              # trajectory: its yaw spline, else the direction of travel; travel: the direction of travel; fixed: fixed_yaw_deg; one of trajectory, travel, fixed
  fixed_yaw_deg: 0.0            # heading in fixed mode, ENU (0 = east, 90 = north), deg; range [-180, 180]
  max_rate_degps: 60.0          # yaw rate limit of the commanded heading, deg/s; range [1, 1000]
  min_speed_mps: 0.3            # below this horizontal speed the heading is kept (travel direction undefined), m/s; range [0, 10]

trajectory:                     # what a planner trajectory must satisfy to be flown
  max_start_age_s: 0.5          # a trajectory starting more than this before it arrived is refused, s; range [0.001, 60]
  max_start_lead_s: 2.0         # a trajectory starting more than this after it arrived is refused, s; range [0.001, 60]
  max_duration_s: 300.0         # longer trajectories are refused, s; range [0.1, 3600]
  max_velocity_mps: 3.0         # a velocity control point above this is refused (the curve stays below its control points), m/s; range [0.1, 50]
  max_acceleration_mps2: 6.0    # likewise for acceleration control points, m/s^2; range [0.1, 100]
  rest_speed_mps: 0.05          # a trajectory ending slower than this ends at rest (hold its end; else brake), m/s; range [0.001, 1]

takeoff:
  climb_rate_mps: 0.7           # PX4: climb rate of the take-off setpoint ramp, m/s; range [0.05, 5]
  min_height_m: 0.5             # a take-off target less than this above the vehicle is refused, m; range [0.05, 10]
  max_altitude_m: 10.0          # a take-off target above this world z is refused, m; range [0.1, 500]
  reached_tolerance_m: 0.15     # within this of the target height the take-off is done, m; range [0.01, 2]

failsafe:
  planner:                      # the trajectory source's health
    enabled: true               # brake and hold when the planner's health is gone while following
    instance: planner           # the system/health key of the trajectory source
    timeout_s: 2.5              # no health sample for this long (health is 1 Hz), or state stopping/error: gone, s; range [0.1, 60]
  ground_link:                  # the link to the ground station
    source: health              # health: the ground link is alive while system/health of `instance` arrives; none: not watched; one of none, health
    instance: ground            # the ground station's system/health key
    timeout_s: 5.0              # silent this long after having been seen: ground link lost, s; range [0.1, 600]
    action: hold                # what the bridge does when the ground link is lost: continue, hold (brake and hold) or land; one of continue, hold, land

geofence:
  enabled: true                 # brake and hold at the fence (the vehicle outside, or a trajectory that would stop outside)
  min_m: [-50.0, -50.0, -1.0]   # world ENU lower corner, m
  max_m: [50.0, 50.0, 10.0]     # world ENU upper corner, m

status:
  period_s: 0.5                 # vehicle/status at least this often (and at once on every change), s; range [0.05, 10]
