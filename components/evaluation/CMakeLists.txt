# kestrel_evaluation: the one test and benchmark harness, and the only component besides the
# simulator's own that may depend on it. The judge of simulated flights (the flight as ground truth
# saw it, the report files), scoring perception against the true agents (CLEAR-MOT), scripted
# flights through a world, and the truth-fed inputs of the map's tests (scans, obstacle lists,
# voxel truth). Tests, benchmarks and kestrel-mission link it; nothing that flies a real vehicle does.
kestrel_library(NAME kestrel_evaluation
  SOURCES
    src/flight_record.cpp src/perception_score.cpp src/report.cpp
    src/mot_eval.cpp src/scripted_flight.cpp
    src/depth_scan.cpp src/truth_obstacles.cpp src/sim_feed.cpp src/voxel_truth.cpp src/truth_track.cpp
  PUBLIC_LIBS kestrel_common kestrel_mapping kestrel_sim_world Eigen3::Eigen
  PRIVATE_LIBS kestrel_json)

# kestrel_evaluation_msgs: sim/truth as TruthSample (truth_msg.hpp), for judges that read DDS.
if(TARGET kestrel_runtime)
  kestrel_msgs_library(NAME kestrel_evaluation_msgs SOURCES msgs/truth_msg.cpp INCLUDE_DIR msgs/include LIBS kestrel_evaluation)
endif()

# kestrel-mission: flies the simulator's scenario with the mission sequencer (components/mission)
# through the stack's topics, and judges it by ground truth.
if(TARGET kestrel_runtime AND TARGET kestrel_sim_world)
  kestrel_executable(NAME kestrel-mission
    SOURCES process/main.cpp process/mission_process.cpp
    LIBS kestrel_evaluation kestrel_mission_msgs kestrel_sim_world kestrel_runtime spdlog::spdlog)
endif()
