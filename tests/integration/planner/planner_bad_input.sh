#!/usr/bin/env bash
# kestrel-planner and bad input at the process level (planner issue, "Bad input"):
#  1. configuration errors stop start-up: exit 2, one line naming the key;
#  2. while running, kestrel-test-planner-poke feeds it malformed messages, refusable goals and
#     stale streams and judges planner/status, planner/trajectory and health;
#  3. SIGTERM stops it cleanly (exit 0).
set -uo pipefail
bin=${KESTREL_BIN_DIR:?}
. "$(cd "$(dirname "$0")/.." && pwd)/checks.sh"

echo "== configuration errors stop start-up naming the key"
for kv in "limits.max_velocity_mps=-1" "process.step_rate_hz=2" "obstacles.timeout_s=abc" "map.bounds_min_m=[0,0]" \
          "limits.min_altitude_m=2.5"; do
  refused_naming "${kv%%=*}" "--set $kv" "$bin/kestrel-planner" --name planner-config-test --set "$kv"
done

echo "== bad input while running"
"$bin/kestrel-planner" --set "map.bounds_min_m=[-5.0, -5.0, 0.0]" --set "map.bounds_max_m=[5.0, 5.0, 3.0]" \
  > "$tmp/planner.log" 2>&1 &
planner_pid=$!
"$bin/kestrel-test-planner-poke" || fail=1
still_running $planner_pid kestrel-planner

echo "== SIGTERM: clean stop"
stops_cleanly $planner_pid
finish kestrel-planner "$tmp/planner.log"
