# kestrel_evaluation: the judge of simulated flights, and the only component besides the
# simulator's own that may depend on it: the flight as ground truth saw it, perception against the
# true agents, the report files. Tests, benchmarks and kestrel-mission link it; nothing that flies
# a real vehicle does.
kestrel_library(NAME kestrel_evaluation
  SOURCES src/flight_record.cpp src/perception_score.cpp src/report.cpp
  PUBLIC_LIBS kestrel_common
  PRIVATE_LIBS kestrel_json)

# kestrel-mission: flies the simulator's scenario with the mission sequencer (components/mission)
# through the stack's topics, and judges it by ground truth.
if(TARGET kestrel_runtime AND TARGET kestrel_sim_world)
  kestrel_executable(NAME kestrel-mission
    SOURCES process/main.cpp process/mission_process.cpp
    LIBS kestrel_evaluation kestrel_mission_msgs kestrel_sim_world kestrel_runtime spdlog::spdlog)
endif()
