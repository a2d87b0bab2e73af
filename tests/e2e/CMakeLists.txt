# Closed-loop end-to-end tests (label e2e): the whole stack as separate processes over DDS,
# judged by the simulator's ground truth. Each runs one flight through tools/demo's launch file.
kestrel_executable(NAME kestrel-test-truth-judge SOURCES truth_judge.cpp LIBS kestrel_test_program kestrel_runtime kestrel_json spdlog::spdlog)

set(here ${CMAKE_CURRENT_SOURCE_DIR})
# Hovering in corridor_person: the person walks down the corridor at the vehicle at 1.6 m/s
# (agents start when the stack takes control) and turns at the end wall; the vehicle must
# dodge him and come back. 20 s covers the first encounter (at ~10 s).
# It used to fail 3 runs in 10 (the vehicle went back to the held point as he turned round at
# the end wall 0.7 m behind it). Since the planner flies the scenario's flight area (its box, and
# the paper's 1.5 m/s there) without wall-bounded predictions: 10 of 10 in a row, and 8 of 10
# while the machine was also running three planner benchmarks and a rebuild.
kestrel_script_test(NAME e2e_corridor_person_dodge DOMAIN 150 TIMEOUT 240 LABELS e2e
  COMMAND ${here}/flight.sh corridor_person_dodge corridor_person 1 hold 20 25580 25540 --approach 1.0)
# A crossing flight: 28 m among 40 static obstacles, a person crossing the course at 2 m/s.
kestrel_script_test(NAME e2e_crossing_flight DOMAIN 151 TIMEOUT 240 LABELS e2e
  COMMAND ${here}/flight.sh crossing_flight crossing 1 goal 0 25581 25541)
# Its flight.mcap replayed into fresh perception, map and planner (tools/replay): the same obstacles.
kestrel_script_test(NAME e2e_replay_crossing DOMAIN 152 TIMEOUT 240 LABELS e2e
  COMMAND ${here}/replay.sh crossing_flight crossing 1)
set_tests_properties(e2e_crossing_flight PROPERTIES FIXTURES_SETUP crossing_flight_recording)
set_tests_properties(e2e_replay_crossing PROPERTIES FIXTURES_REQUIRED crossing_flight_recording)
set_tests_properties(e2e_corridor_person_dodge e2e_crossing_flight e2e_replay_crossing PROPERTIES RUN_SERIAL TRUE)
