#!/usr/bin/env bash
# kill -9 the recorder mid-recording: the file must be readable by @mcap/core's stream reader up to
# its last complete chunk, losing at most that chunk, and `kestrel bag recover` must turn it into a
# complete, indexed file with those messages. Depth is left out, so chunks close by time (1 s by
# default: depth fills a 4 MiB chunk every 5 frames); the loss allowed is that second plus 0.5 s
# for the writer to wake under load.
source "$(dirname "$0")/lib.sh"
start_sim 27590
"$bin/kestrel" record -o "$work/killed.mcap" --exclude camera/depth/image_rect_raw >"$work/record.log" 2>&1 &
rec=$!
pids+=("$rec")
wait_for_line "$work/record.log" "kestrel record: recording" 30 || fail "the recorder did not start"
# Let it write a few chunks first (a condition on the file, read by scanning: no summary yet).
deadline=$((SECONDS + 60))
until [ "$("$bin/kestrel" bag info "$work/killed.mcap" 2>/dev/null | sed -n 's/^Chunks: *\([0-9]*\).*/\1/p')" -ge 3 ] 2>/dev/null; do
  [ $SECONDS -ge $deadline ] && { fail "no 3 chunks written within 60 s"; break; }
  sleep 0.1
done
sleep 0.6  # not a wait for anything: it puts the kill in the middle of the next chunk's second
killed_at=$(date +%s.%N)
kill -KILL "$rec"
wait "$rec" 2>/dev/null
stop_sim
node "$here/check_truncated.js" "$work/killed.mcap" "$modules" --killed-at "$killed_at" --max-loss-s 1.5 \
  --json "$work/truncated.json" || fail "the killed file"
"$bin/kestrel" bag info "$work/killed.mcap" >"$work/info.log" 2>&1
rc=$?
cat "$work/info.log"
[ "$rc" = 1 ] && grep -q "offset [0-9]*:" "$work/info.log" || fail "bag info should name where the file ends (exit 1), got $rc"
"$bin/kestrel" bag recover "$work/killed.mcap" -o "$work/recovered.mcap" || fail "bag recover"
node "$here/check_recording.js" "$work/recovered.mcap" "$modules" || fail "the recovered file"
streamed=$(node -e "console.log(JSON.parse(require('fs').readFileSync('$work/truncated.json')).messages)")
recovered=$(messages "$work/recovered.mcap")
[ "$streamed" = "$recovered" ] && ok "recovered $recovered messages, all the stream reader read" ||
  fail "recovered $recovered messages, the stream reader read $streamed"
[ $failures = 0 ] && echo "PASS: crash safety" || { echo "$failures failures"; exit 1; }
