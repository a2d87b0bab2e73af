# kestrel_mission (no DDS, no simulator): what an operator's tool needs to fly one vehicle: the
# flight sequence (ARM -> TAKEOFF -> START_FOLLOWING -> goal -> LAND) decided from the bridge's
# vehicle/status and odometry only, and the watch on the components a flight needs. The
# simulated mission (components/evaluation's kestrel-mission), the ground station and
# `kestrel cmd` use it.
kestrel_library(NAME kestrel_mission
  SOURCES src/vehicle_types.cpp src/sequencer.cpp src/component_watch.cpp
  PUBLIC_LIBS Eigen3::Eigen)

# kestrel_mission_msgs: its types <-> the topics (vehicle/status, vehicle/odometry, commands, goal).
if(TARGET kestrel_runtime)
  kestrel_msgs_library(NAME kestrel_mission_msgs SOURCES msgs/mission_msgs.cpp INCLUDE_DIR msgs/include LIBS kestrel_mission)
endif()
