# kestrel_sim: the simulator library (no DDS) and, later, the kestrel-sim process.
#   world.cmake   -> kestrel_sim_world:   scenarios, static obstacles, moving agents, ray casting,
#                                          the D455 depth renderer, ground truth, top-down pictures
#   vehicle.cmake -> kestrel_sim_vehicle: quadrotor dynamics, the PX4-like controller and
#                                          the flight-controller (MAVLink) endpoint logic
include(${CMAKE_CURRENT_SOURCE_DIR}/world.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/vehicle.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/process.cmake OPTIONAL)
