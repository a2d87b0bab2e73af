#!/usr/bin/env bash
# kestrel-planner and bad input at the process level (planner issue, "Bad input"):
#  1. configuration errors stop start-up: exit 2, one line naming the key;
#  2. while running, kestrel-test-planner-poke feeds it malformed messages, refusable goals and
#     stale streams and judges planner/status, planner/trajectory and health;
#  3. SIGTERM stops it cleanly (exit 0).
set -uo pipefail
bin=${KESTREL_BIN_DIR:?}
tmp=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$tmp"' EXIT
fail=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; fail=1; }

echo "== configuration errors stop start-up naming the key"
for kv in "limits.max_velocity_mps=-1" "process.step_rate_hz=2" "obstacles.timeout_s=abc" "map.bounds_min_m=[0,0]" \
          "limits.min_altitude_m=2.5"; do
  key=${kv%%=*}
  err=$("$bin/kestrel-planner" --name planner-config-test --set "$kv" 2>&1 >/dev/null)
  code=$?
  lines=$(grep -c . <<<"$err")
  if [ "$code" -eq 2 ] && [ "$lines" -eq 1 ] && grep -qF "$key" <<<"$err"; then
    ok "--set $kv: exit 2: $err"
  else
    bad "--set $kv: exit $code, $lines lines: $err"
  fi
done

echo "== bad input while running"
"$bin/kestrel-planner" --set "map.bounds_min_m=[-5.0, -5.0, 0.0]" --set "map.bounds_max_m=[5.0, 5.0, 3.0]" \
  > "$tmp/planner.log" 2>&1 &
planner_pid=$!
"$bin/kestrel-test-planner-poke" || fail=1
kill -0 $planner_pid 2>/dev/null && ok "kestrel-planner still running" || bad "kestrel-planner died"

echo "== SIGTERM: clean stop"
kill -TERM $planner_pid
wait $planner_pid
code=$?
[ "$code" -eq 0 ] && ok "exit code 0" || bad "exit code $code"
[ $fail -eq 0 ] || { echo "--- kestrel-planner log"; cat "$tmp/planner.log"; }
exit $fail
