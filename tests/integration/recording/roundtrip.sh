#!/usr/bin/env bash
# record -> play -> record again: the second file holds the first's messages, per topic in the same
# order with the same payload bytes (compare_recordings.js). A: the simulator for 5 s (depth,
# camera info, truth, obstacles, health), lz4 chunks. B: uncompressed chunks (the flights' are
# zstd: every compression is read by @mcap/core, check_recording.js), recording a playback of A, stopped once it has as many
# messages as A; play waits until every topic it plays has B's reader. Across topics DDS keeps no
# order: different writers reach a recorder through different threads (a shared-memory writer's
# first sample waits for the reader to map the writer's segment, 10-25 ms), and a loaded machine
# (the recording tests side by side under ctest -j2) delays one stream against another by up to
# ~0.3 s; so across topics B may swap messages A logged up to 1 s apart (the largest is printed).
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
node "$here/compare_recordings.js" "$work/a.mcap" "$work/b.mcap" "$modules" --same-time-ms 1000 || fail "A and B differ"
# Part of it, faster, as another vehicle: play --topics sim/truth --start 2 --rate 4 --vehicle
# uav7 gives exactly A's truth messages from 2 s on, with their bytes, on uav7's topics.
truth=$(node -e "
  const r = require('$modules/@mcap/core'); const s = require('$modules/@mcap/support');
  (async () => { const st = new r.McapStreamReader({ decompressHandlers: await s.loadDecompressHandlers() });
    st.append(require('fs').readFileSync('$work/a.mcap')); const ch = {}; let first, n = 0; const logs = [];
    for (let x; (x = st.nextRecord());) { if (x.type === 'Channel') ch[x.id] = x.topic;
      if (x.type === 'Message') { if (first === undefined || x.logTime < first) first = x.logTime; if (ch[x.channelId].endsWith('/sim/truth')) logs.push(x.logTime); } }
    console.log(logs.filter((t) => t >= first + 2000000000n).length); })();")
"$bin/kestrel" record -o "$work/c.mcap" --vehicle uav7 --topics sim/truth --max-messages "$truth" >"$work/record_c.log" 2>&1 &
rec_c=$!
pids+=("$rec_c")
wait_for_line "$work/record_c.log" "kestrel record: recording" 30 || fail "recorder C did not start"
"$bin/kestrel" play "$work/a.mcap" --topics sim/truth --start 2 --rate 4 --vehicle uav7 --wait-for-subscribers 30 \
  >"$work/play_c.log" 2>&1 || fail "play --start --rate --vehicle"
wait_exit "$rec_c" 60 || fail "recorder C did not reach $truth messages"
node "$here/compare_recordings.js" "$work/a.mcap" "$work/c.mcap" "$modules" --a-topics sim/truth --a-start-s 2 --any-vehicle ||
  fail "C is not A's truth from 2 s on"
[ $failures = 0 ] && echo "PASS: round trip" || { echo "$failures failures"; exit 1; }
