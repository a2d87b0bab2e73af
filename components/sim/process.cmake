# kestrel-sim: the simulator process. A thin shell (process/) around kestrel_sim_world and
# kestrel_sim_vehicle: real-time physics and the PX4-like MAVLink endpoint on UDP, the depth
# camera on DDS, ground truth on sim/truth.
kestrel_executable(NAME kestrel-sim
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/process/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/process/sim_process.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/process/sim_parameters.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/process/sim_messages.cpp
  LIBS kestrel_sim_world kestrel_sim_vehicle kestrel_runtime kestrel_mavlink spdlog::spdlog)
