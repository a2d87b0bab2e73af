# kestrel_trajectory: B-spline evaluation against hand-worked values; the message conversion
# (needs the DDS types: only with the runtime) field for field both ways.
kestrel_gtest(NAME test_trajectory SOURCES test_uniform_bspline.cpp LIBS kestrel_trajectory)
if(TARGET kestrel_trajectory_msgs)
  kestrel_gtest(NAME test_trajectory_msg SOURCES test_trajectory_msg.cpp LIBS kestrel_trajectory_msgs)
endif()
