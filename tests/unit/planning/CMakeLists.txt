kestrel_gtest(NAME test_planning
  SOURCES
    test_obvp.cpp
    test_cost_terms.cpp
    test_kinodynamic_search.cpp
    test_optimizer.cpp
    test_replan_fsm.cpp
    test_planner_parameters.cpp
    test_flight_area.cpp
    test_predicted_obstacles.cpp
    test_static_start.cpp
    test_replan_fsm_process_inputs.cpp
    test_replan_fsm_rest.cpp
    test_brakes.cpp
    test_yaw_planner.cpp
  LIBS kestrel_planning)
# Every combination of the replan state machine's inputs (8064 steps, a few seconds): its own
# binary, so ctest runs it beside test_planning.
kestrel_gtest(NAME test_replan_fsm_all_inputs SOURCES test_replan_fsm_all_inputs.cpp LIBS kestrel_planning)
# kestrel-planner's message conversions (needs the DDS types: only with the runtime).
if(TARGET kestrel_planning_msgs)
  kestrel_gtest(NAME test_planner_messages SOURCES process/test_planner_messages.cpp LIBS kestrel_planning_msgs)
endif()
