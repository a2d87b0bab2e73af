#!/usr/bin/env bash
# A recorded flight replayed into fresh perception, map and planner (tools/replay) reproduces their
# outputs: the e2e crossing flight's flight.mcap (the fixture e2e_crossing_flight leaves), compared
# with compare_replay.js. Bounds from the replays measured when this was written (2026-12-22):
# 98 % of the flight's perception frames processed again, every one of them with the same obstacles
# (0 m apart); they leave room for a loaded machine dropping more frames in either run.
#   replay.sh FLIGHT_NAME SCENARIO SEED
set -u
name=$1 scenario=$2 seed=$3
src=${KESTREL_SOURCE_DIR:?} out=${KESTREL_BINARY_DIR:?}/e2e/${name}_replay
flight=${KESTREL_BINARY_DIR}/e2e/$name/${scenario}_seed$seed/flight.mcap
[ -f "$flight" ] || { echo "FAIL: no $flight (the e2e flight $name must run first: it is this test's fixture)"; exit 1; }
rm -rf "$out"
"$src/tools/replay" "$flight" --out "$out" --require frames_common_min=0.8 same_obstacle_count_min=0.95 \
  obstacles_position_p50_max_m=0.01 obstacles_position_p99_max_m=0.1 trajectories_replay_min=10
rc=$?
[ $rc = 0 ] && echo "PASS: replay of $name" || echo "FAIL: replay of $name (exit $rc)"
exit $rc
