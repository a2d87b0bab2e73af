#!/usr/bin/env bash
# kestrel-map and bad input at the process level (map server issue, item 5):
#  1. an unreadable prior .bt (garbage, missing): start-up refused, exit 2, one line naming the file;
#  2. while running: scans with NaN points, malformed clouds, SAVE to an unwritable path
#     (kestrel-test-map-poke judges health and map/local: counted, reported, nothing lost);
#  3. SIGUSR1 saves; SIGTERM stops cleanly (exit 0) and saves at exit;
#  4. the saved file is a valid prior: a restart with it shows the wall without any scan.
set -uo pipefail
bin=${KESTREL_BIN_DIR:?}
. "$(cd "$(dirname "$0")/.." && pwd)/wait.sh"
. "$(cd "$(dirname "$0")/.." && pwd)/checks.sh"

echo "== unreadable prior maps are refused at start-up"
printf 'not an octree at all\n' > "$tmp/garbage.bt"
for prior in "$tmp/garbage.bt" "$tmp/missing.bt"; do
  refused_naming "$prior" "prior $(basename "$prior")" "$bin/kestrel-map" --name map-prior-test \
    --set "persistence.prior_map=$prior" --set persistence.save_on_exit=false
done

echo "== bad input while running"
"$bin/kestrel-map" --set "persistence.save_path=$tmp/exit.bt" > "$tmp/map.log" 2>&1 &
map_pid=$!
"$bin/kestrel-test-map-poke" --save-path "$tmp/command.bt" || fail=1
still_running $map_pid kestrel-map

echo "== SIGUSR1 saves to persistence.save_path"
kill -USR1 $map_pid
# The save is done when kestrel-map says so (the file may exist, half written, before).
wait_for 30 "kestrel-map to log the SIGUSR1 save" has_line "$tmp/map.log" "SIGUSR1: saved map to" || fail=1
[ -s "$tmp/exit.bt" ] && ok "SIGUSR1 wrote exit.bt ($(stat -c %s "$tmp/exit.bt") bytes)" || bad "SIGUSR1: no exit.bt"
rm -f "$tmp/exit.bt"

echo "== SIGTERM: clean stop and the exit save"
stops_cleanly $map_pid
[ -s "$tmp/exit.bt" ] && ok "saved at exit ($(stat -c %s "$tmp/exit.bt") bytes)" || bad "no save at exit"
grep -q "SIGUSR1: wrote\|SIGUSR1: saved\|SIGUSR1" "$tmp/map.log" || bad "no SIGUSR1 line in the log"

echo "== the saved map as a prior"
"$bin/kestrel-map" --set "persistence.prior_map=$tmp/exit.bt" --set persistence.save_on_exit=false > "$tmp/map2.log" 2>&1 &
map_pid=$!
"$bin/kestrel-test-map-poke" --mode prior || fail=1
kill -TERM $map_pid
wait $map_pid || bad "second kestrel-map exited non-zero"
finish kestrel-map "$tmp/map.log"
