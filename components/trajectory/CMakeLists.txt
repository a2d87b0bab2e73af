# kestrel_trajectory: the trajectory the planner writes and the flight-controller bridge samples
# (paper §IV-B): the uniform B-spline, its scalar twin for the heading, and the Trajectory type,
# field for field kestrel_msgs/BsplineTrajectory. Eigen only, no DDS, so the bridge links neither
# the planner nor the map (nor OctoMap) to fly a trajectory.
kestrel_library(NAME kestrel_trajectory
  SOURCES src/uniform_bspline.cpp src/trajectory.cpp
  PUBLIC_LIBS Eigen3::Eigen)

# kestrel_trajectory_msgs: the one conversion from and to kestrel_msgs/BsplineTrajectory.
if(TARGET kestrel_runtime)
  kestrel_msgs_library(NAME kestrel_trajectory_msgs SOURCES msgs/trajectory_msg.cpp INCLUDE_DIR msgs/include LIBS kestrel_trajectory)
endif()
