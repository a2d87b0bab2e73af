# kestrel_mission (no DDS): the closed-loop flight's judge and report: the flight as ground truth
# saw it, perception against truth, the report files. kestrel-mission flies a scenario through the
# stack's topics and writes that report.
kestrel_library(NAME kestrel_mission
  SOURCES src/flight_record.cpp src/perception_score.cpp src/report.cpp
  PUBLIC_LIBS kestrel_common
  PRIVATE_LIBS kestrel_json)

kestrel_executable(NAME kestrel-mission
  SOURCES process/main.cpp process/mission_process.cpp
  LIBS kestrel_mission kestrel_sim_world kestrel_runtime spdlog::spdlog)
