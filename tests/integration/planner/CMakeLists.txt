# kestrel-planner's tests (enabled by add_subdirectory(planner) in tests/integration/CMakeLists.txt):
# (its unit tests are in tests/unit/planning: test_planner_messages and, in test_planning, the
# state machine with the process's inputs, brakes and the process keys)
#   integration_planner_flight     kestrel-sim + kestrel-fc-bridge + truth-fed scans + kestrel-map +
#                                  kestrel-planner through `kestrel launch`; kestrel-test-planner-flight
#                                  arms, takes off, follows, sends a goal behind a pillar and judges
#                                  from real topics (continuity, status, truth; latency printed)
#   integration_planner_walker     the same with a walker pacing across the flight line, known from
#                                  truth-fed perception (scan and obstacles: kestrel-test-truth-
#                                  perception-pub; obstacles required); there and
#                                  back, the obstacle stream cut for 1 s on the way back: brake,
#                                  report, recover
kestrel_executable(NAME kestrel-test-planner-flight SOURCES planner_flight_main.cpp flight_streams.cpp
  LIBS kestrel_test_program kestrel_evaluation_msgs kestrel_planning kestrel_trajectory_msgs kestrel_test_wait kestrel_runtime spdlog::spdlog)

set(here ${CMAKE_CURRENT_SOURCE_DIR})
kestrel_script_test(NAME integration_planner_flight DOMAIN 153 TIMEOUT 90
  COMMAND ${CMAKE_BINARY_DIR}/bin/kestrel launch ${here}/flight.yaml --arg tests_dir=${here}
          --arg fc_port=24880 --arg bridge_port=24840)
kestrel_executable(NAME kestrel-test-truth-perception-pub SOURCES truth_perception_pub.cpp
  LIBS kestrel_test_program kestrel_test_truth_depth_feed kestrel_mapping_msgs kestrel_evaluation kestrel_runtime spdlog::spdlog)
kestrel_script_test(NAME integration_planner_walker DOMAIN 154 TIMEOUT 90
  COMMAND ${CMAKE_BINARY_DIR}/bin/kestrel launch ${here}/walker_flight.yaml --arg tests_dir=${here}
          --arg fc_port=24881 --arg bridge_port=24841 --arg stop_file=${CMAKE_BINARY_DIR}/planner-walker-obstacles-stop)
kestrel_executable(NAME kestrel-test-planner-poke SOURCES planner_poke.cpp
  LIBS kestrel_test_program kestrel_planning kestrel_trajectory_msgs kestrel_mapping_msgs kestrel_test_wait kestrel_runtime spdlog::spdlog)
kestrel_script_test(NAME integration_planner_bad_input DOMAIN 155 TIMEOUT 90 COMMAND ${here}/planner_bad_input.sh)
