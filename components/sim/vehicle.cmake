# kestrel_sim_vehicle: the simulated quadrotor (translational dynamics with thrust, attitude and
# yaw lags, drag, ground contact), the PX4-like position controller, the flight logic around
# them (arming, takeoff, hold, land, offboard and its loss failsafe, battery) and the MAVLink v2
# flight-controller endpoint that speaks like PX4 SITL. Plain C++, no DDS. See VEHICLE.md.
kestrel_library(NAME kestrel_sim_vehicle
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/src/quadrotor.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/position_controller.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/vehicle_battery.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/vehicle_params.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/vehicle_autopilot.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/fc_endpoint.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/fc_endpoint_telemetry.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/realtime_stamps.cpp
  PUBLIC_LIBS kestrel_mavlink kestrel_common)
