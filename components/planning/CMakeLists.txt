# kestrel_planning: the planner's library (no DDS), paper §IV: dynamic-obstacle kinodynamic
# search, ESDF-free B-spline optimisation (L-BFGS), final checks and the replan state machine.
# The kestrel-planner process (main.cpp) comes with the DDS runtime.
kestrel_library(NAME kestrel_planning
  SOURCES
    src/uniform_bspline.cpp
    src/trajectory.cpp
    src/obvp.cpp
    src/predicted_obstacles.cpp
    src/kinodynamic_path.cpp
    src/kinodynamic_search.cpp
    src/bspline_fit.cpp
    src/cost_terms.cpp
    src/grid_astar.cpp
    src/anchor_builder.cpp
    src/trajectory_checker.cpp
    src/bspline_optimizer.cpp
    src/planner.cpp
    src/input_checks.cpp
    src/brake.cpp
    src/yaw_planner.cpp
    src/replan_fsm.cpp
    src/planner_parameters.cpp
  PUBLIC_LIBS kestrel_common kestrel_mapping Eigen3::Eigen)
