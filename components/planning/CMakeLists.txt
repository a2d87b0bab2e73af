# kestrel_planning: the planner's library (no DDS), paper §IV: dynamic-obstacle kinodynamic
# search, ESDF-free B-spline optimisation (L-BFGS), final checks and the replan state machine.
# The kestrel-planner process (main.cpp, process/) is below.
kestrel_library(NAME kestrel_planning
  SOURCES
    src/obvp.cpp
    src/predicted_obstacles.cpp
    src/static_start.cpp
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
    src/replan_config.cpp
    src/fsm_inputs.cpp
    src/replan_fsm.cpp
    src/replan_fsm_replan.cpp
    src/replan_fsm_geometry.cpp
    src/planner_parameters.cpp
    src/flight_area.cpp
  PUBLIC_LIBS kestrel_common kestrel_trajectory kestrel_mapping Eigen3::Eigen)

# The process kestrel-planner: message conversions (a library: the integration test's programs
# and tests use them too) and the thin shell around ReplanFsm.
if(TARGET kestrel_runtime)
  kestrel_msgs_library(NAME kestrel_planning_msgs SOURCES process/planner_messages.cpp INCLUDE_DIR process LIBS kestrel_planning PRIVATE_LIBS kestrel_trajectory_msgs)
  kestrel_executable(NAME kestrel-planner
    SOURCES main.cpp process/planner_process.cpp
    LIBS kestrel_planning_msgs kestrel_runtime spdlog::spdlog)
endif()
