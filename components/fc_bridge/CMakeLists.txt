# kestrel_fc: the flight-controller bridge library (no DDS): MAVLink link handling, odometry
# conversion NED/FRD -> ENU/FLU with FC-to-system clock mapping, B-spline sampling
# (kestrel_trajectory: the bridge links neither the planner nor the map), yaw policy, failsafe
# state machine, PX4/ArduPilot command sequences.
# kestrel-fc-bridge (main.cpp + process/) is the DDS shell around it.
kestrel_library(NAME kestrel_fc
  SOURCES
    src/angles.cpp
    src/clock_mapper.cpp
    src/odometry_converter.cpp
    src/motion_rules.cpp
    src/yaw.cpp
    src/geofence.cpp
    src/flight_trajectory.cpp
    src/setpoint.cpp
    src/setpoint_generator.cpp
    src/failsafe.cpp
    src/autopilot.cpp
    src/fc_link_monitor.cpp
    src/command_runner.cpp
    src/bridge_config.cpp
    src/bridge.cpp
    src/bridge_commands.cpp
    src/parameters.cpp
    src/periodic_loop.cpp
    src/pi_mutex.cpp
  PUBLIC_LIBS kestrel_common kestrel_mavlink kestrel_trajectory Eigen3::Eigen
  PRIVATE_LIBS Threads::Threads)

kestrel_executable(NAME kestrel-fc-bridge
  SOURCES main.cpp process/fc_bridge_process.cpp process/messages.cpp
  LIBS kestrel_fc kestrel_trajectory_msgs kestrel_runtime spdlog::spdlog)
