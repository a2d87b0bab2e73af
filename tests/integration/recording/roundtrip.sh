#!/usr/bin/env bash
# record -> play -> record again: the second file holds the first's messages, per topic in the same
# order with the same payload bytes (compare_recordings.js). A: the simulator for 5 s (depth,
# camera info, truth, obstacles, health), lz4 chunks. B: uncompressed chunks (the flights' are
# zstd: every compression is read by @mcap/core, check_recording.js), recording a playback of A, stopped once it has as many
# messages as A; play waits until every topic it plays has B's reader. Across topics B may swap
# messages A logged less than 50 ms apart: different writers reach a recorder through different
# DDS threads, and a shared-memory writer's first sample waits for the reader to map the writer's
# segment (10-25 ms measured here).
source "$(dirname "$0")/lib.sh"
start_sim 27580
"$bin/kestrel" record -o "$work/a.mcap" --compression lz4 --duration 5 >"$work/record_a.log" 2>&1 || { fail "record A"; cat "$work/record_a.log"; }
stop_sim
n=$(messages "$work/a.mcap")
echo "A: $n messages"
"$bin/kestrel" record -o "$work/b.mcap" --compression none --max-messages "$n" >"$work/record_b.log" 2>&1 &
rec_b=$!
pids+=("$rec_b")
wait_for_line "$work/record_b.log" "kestrel record: recording" 30 || fail "recorder B did not start"
"$bin/kestrel" play "$work/a.mcap" --wait-for-subscribers 30 --stats "$work/play.json" 2>&1 | tee "$work/play.log"
[ "${PIPESTATUS[0]}" = 0 ] || fail "play exited non-zero"
wait_exit "$rec_b" 60
rc=$?
cat "$work/record_b.log"
[ "$rc" = 0 ] || fail "recorder B did not reach $n messages (exit $rc)"
for f in a b; do node "$here/check_recording.js" "$work/$f.mcap" "$modules" || fail "$f.mcap"; done
node "$here/compare_recordings.js" "$work/a.mcap" "$work/b.mcap" "$modules" --same-time-ms 50 || fail "A and B differ"
[ $failures = 0 ] && echo "PASS: round trip" || { echo "$failures failures"; exit 1; }
