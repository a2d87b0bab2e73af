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
  add_library(kestrel_mission_msgs STATIC msgs/mission_msgs.cpp)
  target_include_directories(kestrel_mission_msgs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/msgs/include)
  target_compile_options(kestrel_mission_msgs PRIVATE ${KESTREL_WARNINGS})
  target_link_libraries(kestrel_mission_msgs PUBLIC kestrel_mission kestrel_runtime)
endif()
