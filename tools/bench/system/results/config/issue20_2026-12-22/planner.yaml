# kestrel-planner parameters (components/planning/README.md explains the algorithm).
# SI units. Paper values (§V) where the paper gives them: p_b = 3 (fixed), N_c = 20, Δt ≈ 0.1 s (follows
# from N_c and the searched path's duration).
# Generated from the code's declarations (tools/params-sync): every key is required, unknown keys
# are refused, and each comment is the key's meaning, unit and accepted range.

limits:
  max_velocity_mps: 2.5         # v_m: speed limit of search, J_f and checks, m/s; range [0.1, 20]
  max_acceleration_mps2: 3.0    # a_m: acceleration limit, same users, m/s^2; range [0.1, 30]
  min_altitude_m: 0.5           # flight band in world z (search, checks, goal validation), m; range [-100, 100]
  max_altitude_m: 2.0           # above min_altitude_m; a 1.8 m walker inflated by 0.35 m reaches 2.15 m, so no plan passes over people, m; range [-100, 100]

search:                         # §IV-A dynamic-obstacle kinodynamic A*
  acc_samples_per_axis: 5       # accelerations per axis in [-a_m, a_m] (|a| <= a_m kept); odd; range [3, 11]
  primitive_durations_s: [0.4, 0.8] # durations of every motion primitive; each in (0, 5], s; range each in [1e-09, 5]
  rho: 30.0                     # ρ, weight of time in ∫|u|^2 + ρT, m^2/s^4 per s; range [0.001, 1000000]
  heuristic_weight: 5.0         # multiplies the OBVP heuristic (> 1: faster, less optimal); range [1, 100]
  resolution_m: 0.3             # voxel that merges search nodes, m; range [0.01, 5]
  time_resolution_s: 0.0        # time slot that merges search nodes (0: merge across time; > 0 multiplies the nodes), s; range [0, 10]
  horizon_m: 4.5                # a node this far from the start ends the search, m; range [0.5, 100]
  goal_tolerance_m: 0.2         # a node this close to a local target ends the search, m; range [0.01, 5]
  shot_distance_m: 100.0        # to the final goal (at rest) the analytic expansion is tried from nodes this close (default: from every node; the refinement below finds cruise-then-brake paths), m; range [0.01, 100]
  shot_refinement_expansions: 20 # after the first complete path, expand this many more nodes and keep the cheapest; range [0, 1000000]
  check_step_m: 0.1             # spacing of collision samples along a primitive, m; range [0.01, 1]
  max_expansions: 400           # nodes expanded before giving up (bounds a failing search's time); range [1, 10000000]
  max_nodes: 30000              # node pool size; range [2, 10000000]
  dynamic_clearance_m: 0.0      # added to every ellipsoid semi-axis in the search (paper: 0), m; range [0, 5]
  use_moving_obstacles: true    # false: ablation without ellipsoid checks in the search

map:
  unknown_is_occupied: false    # treat never-observed voxels as obstacles (search, anchors, checks)
  timeout_s: 0.5                # a local map older than this stops planning (brake if moving), s; range [0.01, 60]
  bounds_min_m: [-1000.0, -1000.0, 0.0] # the map (room) in world coordinates: goals outside are refused, the flight box lies inside, predictions stop at it, m
  bounds_max_m: [1000.0, 1000.0, 10.0] # see map.bounds_min_m, m
  bounds_margin_m: 0.3          # the vehicle keeps this far inside the bounds horizontally (walkers turn at the walls); goals beyond are refused, m; range [0, 100]
  bound_predictions: true       # moving obstacles are predicted to stop at these bounds (the room's walls), not walk through
  bound_prediction_growth_max_m: 1.0 # ... and may then turn any way: the prediction grows at the walker's speed, up to this much (unlimited, one walker fills a corridor's end or a corner), m; range [0, 100]
  bound_prediction_reflect: false # ... or turn back there (x, y), along the mirror image of their line, as the simulator's walkers do

optimization:                   # §IV-B ESDF-free B-spline optimisation, J = J_s + λ_f J_f + λ_c J_c + λ_d J_d
  control_points: 20            # N_c (paper: 20); range [7, 200]
  min_knot_span_s: 0.05         # short paths get fewer control points instead of a smaller Δt, s; range [0.005, 1]
  lambda_feasibility: 1000.0    # λ_f; range [0, 1000000000000]
  lambda_static: 1.0e+05        # λ_c (anchor penalty); range [0, 1000000000000]
  lambda_dynamic: 10000.0       # λ_d (moving-ellipsoid penalty); range [0, 1000000000000]
  dynamic_clearance_m: 0.15     # added to every semi-axis in J_d (only control points are penalised), m; range [0, 5]
  dynamic_pair_margin_m: 1.0    # a control point enters J_d for an ellipsoid within its radius + this, m; range [0, 10]
  use_moving_obstacles: true    # false: ablation without J_d
  max_iterations: 100           # L-BFGS iterations per round; range [1, 100000]
  gradient_tolerance: 1.0e-04   # stop when |∇J| falls below this fraction of its value at the round's start; range [1e-12, 0.5]
  cost_tolerance: 1.0e-05       # ... or J improves by less than this fraction over 3 iterations; range [0, 1]
  max_rounds: 4                 # rounds of (anchors, L-BFGS, check) before reporting failure; range [1, 100]
  weight_growth: 4.0            # factor on λ of the term whose obstacle the check still hits; range [1, 1000]
  feasibility_tolerance: 1.05   # the curve may exceed v_m and a_m by this factor; range [1, 2]
  anchors:                      # EGO-Planner-style static anchors from a grid A* around colliding stretches
    clearance_m: 0.1            # anchor plane this far beyond the inflated surface, m; range [0, 2]
    search_margin_m: 1.5        # grid A* box around the stretch's ends, m; range [0.1, 20]
    max_expansions: 20000       # grid A* budget per stretch; range [1, 10000000]
    max_per_control_point: 4    # anchor pairs one control point may collect; range [1, 100]

check:                          # final collision check (§V "with enough clearance")
  time_step_s: 0.02             # sample spacing in time (chords between samples are traversed exactly), s; range [0.001, 0.5]
  dynamic_clearance_m: 0.05     # added to every semi-axis for the check, m; range [0, 5]
  prediction_horizon_s: 3.0     # constant-velocity predictions are used this far ahead of now (search, J_d, check), s; range [0.1, 60]
  hold_s: 1.0                   # a trajectory ending at rest holds its end point: the hold is checked this long after the end, s; range [0, 60]
  prediction_growth_mps: 0.0    # every semi-axis grows this much per second after the obstacle's stamp (prediction uncertainty; paper: 0), m/s; range [0, 10]
  velocity_uncertainty_sigmas: 0.0 # off: each setting measured so far cost corridor_person or the hover dodge (tools/bench/planning/results); ... and this many of the obstacle's velocity sigmas (perception's velocity_covariance: ~1 m/s for a new track, ~0.3 m/s for a walker tracked a second; 0 for the simulator's truth) per second; 0: off; range [0, 10]
  velocity_uncertainty_horizon_s: 60.0 # ... for at most this long: a prediction grows by at most sigmas x its own sigma x this (1 s: a well tracked walker ~0.3 m, a new track up to the cap; 60: no limit within the prediction horizon), s; range [0, 60]
  uncertainty_growth_max_m: 0.3 # those two growths together reach at most this (crossing wants more, the corridor hover dodge less), m; range [0, 100]
  use_moving_obstacles: true    # false: the check ignores moving ellipsoids (diagnostics only)

replan:
  period_s: 0.1                 # periodic replanning (10 Hz), s; range [0.01, 10]
  latency_s: 0.05               # a plan starts from the trajectory state this far ahead of now, s; range [0, 0.99]
  max_tracking_error_m: 0.5     # odometry farther than this from the trajectory: replan from odometry, m; range [0.01, 100]
  no_replan_distance_m: 1.0     # no periodic replans this close to the goal while the trajectory is safe, m; range [0, 100]
  fresh_obstacles_wait_s: 0.05  # with process.obstacles_required, a periodic replan due between two obstacle lists waits up to this long for the next one (plans on the newest perception; 30 Hz lists: at most one frame); 0: replan when due; at most replan.period_s, s; range [0, 10]

goal:
  tolerance_m: 0.3              # goal reached within this distance ..., m; range [0.01, 10]
  speed_tolerance_mps: 0.3      # ... and below this speed, m/s; range [0.01, 10]

local_target:
  distance_m: 4.0               # farther goals are approached through a local target this far ahead, reached at any velocity (<= search.horizon_m), m; range [0.5, 100]

emergency:
  timeout_s: 0.3                # trajectory predicted to collide and no safe plan for this long: brake, s; range [0, 10]
  brake_deceleration_mps2: 4.0  # deceleration of the brake trajectory, m/s^2; range [0.1, 50]
  max_control_acceleration_mps2: 5.5 # a brake's B-spline acceleration control points stay within this (the turn from the current acceleration is ramped as little as that allows); below kestrel-fc-bridge's trajectory.max_acceleration_mps2, which refuses anything above (kestrel launch checks it), m/s^2; range [0.5, 100]
  escape_horizon_m: 1.5         # unsafe and no plan reaches the (local) goal: try one that only gets this far away (0 disables), m; range [0, 100]
  escape_shrink_m: 0.15         # ... then one that also makes every semi-axis this much thinner, before braking (<= perception's margin; 0 disables), m; range [0, 2]
  escape_max_expansions: 100    # search budget of each escape attempt (bounds a bad step's time); range [1, 10000000]

odometry:
  timeout_s: 0.2                # odometry (its stamp) older than this stops planning (brake if moving); also the age limit of vehicle/setpoint, s; range [0.01, 10]

vehicle:                        # the bridge's vehicle/status: on the ground or landing, the planner rests
  status_timeout_s: 2.0         # a vehicle/status older than this is unknown (the bridge sends one at least every 0.5 s): the planner then plans as without it, s; range [0.1, 60]

obstacles:                      # the moving ellipsoids (perception/obstacles)
  timeout_s: 0.3                # an obstacle list whose depth stamp is older than this is stale (not used; with process.obstacles_required it stops planning), s; range [0.01, 60]
  inflation_m: 0.35             # every semi-axis is inflated by this (vehicle radius + margin), or by the message's inflation_m when larger; a centre keeps (semi-axis - this) from the map bounds, m; range [0, 5]
  min_semi_axis_m: 0.2          # zero, negative or tiny semi-axes become this, m; range [0.01, 10]
  max_speed_mps: 15.0           # faster (or non-finite) velocities are taken as unknown (held still), m/s; range [0.1, 100]

yaw:
  enabled: true                 # publish yaw control points facing the direction of travel
  max_rate_radps: 1.5           # yaw rate limit between control points, rad/s; range [0.01, 20]
  min_speed_mps: 0.3            # below this horizontal speed the heading is kept, m/s; range [0, 10]
  turn_first_deg: 40.0          # at rest, a (local) goal farther off the heading than this is faced first, turning in place (the D455 sees +-43 deg); 0: off, deg; range [0, 180]

process:                        # kestrel-planner's loop
  step_rate_hz: 30.0            # the state machine runs this often (checks the current trajectory, replans when due), and on every map, obstacle list and goal; >= 1 / replan.period_s, Hz; range [1, 1000]
  status_rate_hz: 5.0           # planner/status at least this often, and on every replan, Hz; range [2, 100]
  plan_from_setpoints: true     # read vehicle/setpoint: while the bridge holds, takes off or brakes on its own, plans start from what it commands (no jump when it switches to them)
  obstacles_required: true      # a missing or stale perception/obstacles list stops planning (brake if moving); false only where nothing publishes obstacles (tests without perception)
  obstacles_source: perception  # perception (perception/obstacles), sim (kestrel-sim's true agents on sim/obstacles: the benchmark's upper bound) or none (map only: the ablation; needs obstacles_required false); one of perception, sim, none
