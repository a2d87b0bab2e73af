# kestrel_trajectory: the trajectory the planner writes and the flight-controller bridge samples
# (paper §IV-B): the uniform B-spline, its scalar twin for the heading, and the Trajectory type,
# field for field kestrel_msgs/BsplineTrajectory. Eigen only, no DDS, so the bridge links neither
# the planner nor the map (nor OctoMap) to fly a trajectory.
kestrel_library(NAME kestrel_trajectory
  SOURCES src/uniform_bspline.cpp src/trajectory.cpp
  PUBLIC_LIBS Eigen3::Eigen)

# kestrel_trajectory_msgs: the one conversion from and to kestrel_msgs/BsplineTrajectory.
if(TARGET kestrel_runtime)
  add_library(kestrel_trajectory_msgs STATIC msgs/trajectory_msg.cpp)
  target_include_directories(kestrel_trajectory_msgs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/msgs/include)
  target_compile_options(kestrel_trajectory_msgs PRIVATE ${KESTREL_WARNINGS})
  target_link_libraries(kestrel_trajectory_msgs PUBLIC kestrel_trajectory kestrel_runtime)
endif()
