# kestrel-sim's parameter file as a whole: the process's own keys (components/sim/process/
# sim_parameters.cpp, compiled in here: the process is not a library), the camera's and the
# vehicle's, loaded back to the declared defaults, the command-line overrides, bad values.
kestrel_gtest(NAME test_sim_parameters
  SOURCES sim_parameters_test.cpp ${CMAKE_SOURCE_DIR}/components/sim/process/sim_parameters.cpp
  LIBS kestrel_sim_world kestrel_sim_vehicle kestrel_mavlink)
target_include_directories(test_sim_parameters PRIVATE ${CMAKE_SOURCE_DIR}/components/sim/process)
