# kestrel_fc tests: the pieces with worked-out answers (test_fc_bridge), and the bridge against
# MAVLink bytes and the simulated flight controller (test_fc_bridge_loop).
kestrel_gtest(NAME test_fc_bridge
  SOURCES
    frames_test.cpp
    clock_mapper_test.cpp
    odometry_converter_test.cpp
    trajectory_test.cpp
    motion_rules_test.cpp
    yaw_test.cpp
    setpoint_generator_test.cpp
    setpoint_test.cpp
    failsafe_test.cpp
    command_runner_test.cpp
    parameters_test.cpp
    ardupilot_sequence_test.cpp
    periodic_loop_test.cpp
  LIBS kestrel_fc kestrel_planning kestrel_sim_vehicle)  # kestrel_planning: the tests fit their B-splines with bspline_fit

kestrel_gtest(NAME test_fc_bridge_loop
  SOURCES sim_harness.cpp closed_loop_test.cpp closed_loop_failsafe_test.cpp serial_pty_test.cpp
  LIBS kestrel_fc kestrel_planning kestrel_sim_vehicle
  TIMEOUT 300)
