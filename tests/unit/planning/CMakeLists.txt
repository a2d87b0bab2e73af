kestrel_gtest(NAME test_planning
  SOURCES
    test_uniform_bspline.cpp
    test_obvp.cpp
    test_cost_terms.cpp
    test_kinodynamic_search.cpp
    test_optimizer.cpp
    test_replan_fsm.cpp
    test_planner_parameters.cpp
    test_flight_area.cpp
    test_predicted_obstacles.cpp
  LIBS kestrel_planning)
