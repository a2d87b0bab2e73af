# kestrel_sim_vehicle tests: the quadrotor model against analytic values, the position
# controller's step and tracking responses within limits, frame conversions against
# hand-worked values, parameters, the flight logic, and the MAVLink endpoint driven through
# the kestrel_mavlink codec the way a client (fc_bridge, MAVSDK, QGroundControl) drives PX4.
kestrel_gtest(NAME test_sim_vehicle
  SOURCES
    quadrotor_test.cpp
    position_controller_test.cpp
    vehicle_params_test.cpp
    vehicle_autopilot_test.cpp
    fc_endpoint_test.cpp
    realtime_stamps_test.cpp
  LIBS kestrel_sim_vehicle)
