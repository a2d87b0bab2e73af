description: The whole stack flying a simulated scenario - sim, perception, map server, planner, flight-controller bridge, and the mission that flies it and writes the report; or (tools/replay) a recorded flight's sensor data replayed into fresh perception, map and planner.
args:
  scenario: crossing
  seed: "0"              # 0: the scenario file's own seed
  report_dir: report
  hover_s: "0"           # > 0: hold the start position this long instead of flying to the goal
  end_at_first_collision: "false"  # true: a collision ends the flight and lands (success is judged the same)
  obstacles: perception  # the planner's moving obstacles: perception, or sim (the true agents: the benchmark's upper bound), or none
  obstacles_required: "true"  # must be false with obstacles=none
  refree: "true"         # false: the map keeps everything it sees (with obstacles=none: no dynamic handling at all)
  fc_port: "14580"       # the simulated autopilot's MAVLink port (PX4 SITL's)
  bridge_port: "14540"   # the bridge's MAVLink port
  record: "true"         # false: no flight.mcap
  record_exclude: ""     # topics left out of flight.mcap, comma separated (kestrel-bench-system: camera/depth/image_rect_raw)
  record_name: flight.mcap  # the recording's file name in the report folder
  record_compression: zstd  # its chunks: zstd, lz4 or none
  record_stats: ""       # a file for the recorder's counts, bytes, CPU and memory (tools/bench/recording)
  # A replay (tools/replay sets these): no simulator, bridge or mission (fly false); kestrel play
  # replays replay_file's depth, camera info, odometry, goal and setpoints (replay true) into
  # perception, map and planner running on the recording's clock (clock recorded).
  fly: "true"
  replay: "false"
  replay_file: ""
  clock: system
# Recording: each process waits, when it starts, until it knows the recorder's readers, so its
# first samples are in flight.mcap too ("false" with record=false: no wait).
env: {KESTREL_WAIT_FOR_RECORDER: "${record}", KESTREL_CLOCK: "${clock}"}
processes:
  - name: recorder
    # Every topic of the flight into flight.mcap beside report.md (seed 0 would name the folder
    # seed0: tools/demo passes the scenario's own seed). Started first and stopped last, so it
    # holds every message, the processes' final health included; a recorder that fails (a full
    # disk) does not end the flight.
    command: [kestrel, record, -o, "${report_dir}/${scenario}_seed${seed}/${record_name}", --overwrite,
              --exclude, "${record_exclude}", --compression, "${record_compression}", --stats, "${record_stats}"]
    enabled: "${record}"
    required: false
    ready_when: "kestrel record: recording"
    stop_last: true
  - name: sim
    command: [kestrel-sim, --scenario, "${scenario}", --seed, "${seed}",
              --set, "link.bind_port=${fc_port}", --set, "link.remote_port=${bridge_port}"]
    enabled: "${fly}"
  - name: fc_bridge
    command: [kestrel-fc-bridge, --set, "link.udp.bind_port=${bridge_port}", --set, "link.udp.remote_port=${fc_port}"]
    enabled: "${fly}"
  - name: perception
    command: [kestrel-perception]
  - name: map
    command: [kestrel-map, --set, "refree.enabled=${refree}", --set, "persistence.save_path=${report_dir}/map.bt"]
  - name: planner
    # The scenario is also the planner's flight area: its bounds are the flight box, and its
    # vehicle limits cap the planner's (corridor_person: 1.5 m/s, as the paper flew it).
    # Predictions turn back at the scenario's bounds, mirrored (map.bound_prediction_reflect), as
    # the simulator's walkers do, with no growth there (bound_prediction_growth_max_m 0): stopped
    # at the walls instead, or walking through them (the setting before 2026-12-15), the vehicle
    # met the walker coming back - paper_table2_n20_v1 seed 16 and the corridor hover dodge with
    # true obstacles. yaw.min_speed_mps 1.2: below it the heading is kept, so a slow dodge keeps
    # the camera on the walker it dodges (turned to the direction of travel, perception lost him
    # and the vehicle came back into him: 4 of 14 hover dodges). Planning README, "Prediction".
    command: [kestrel-planner, --flight-area, "${scenario}", --set, "map.bound_prediction_reflect=true", --set, "map.bound_prediction_growth_max_m=0",
              --set, "yaw.min_speed_mps=1.2", --set, "process.obstacles_source=${obstacles}",
              --set, "process.obstacles_required=${obstacles_required}"]
  - name: mission
    command: [kestrel-mission, --report-dir, "${report_dir}", --set, "hover_s=${hover_s}",
              --set, "end_at_first_collision=${end_at_first_collision}"]
    enabled: "${fly}"
    exit_with: true
    delay_s: 1.0
  - name: player
    # The inputs perception, map and planner had from the simulator, the bridge and the mission;
    # it waits until each has its subscriber, and the replay ends when it has played them all.
    command: [kestrel, play, "${replay_file}", --clock, "100", --wait-for-subscribers, "30",
              --topics, "camera/depth/image_rect_raw,camera/depth/camera_info,vehicle/odometry,planner/goal,vehicle/setpoint"]
    enabled: "${replay}"
    exit_with: true
