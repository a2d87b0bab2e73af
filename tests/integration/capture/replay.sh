#!/usr/bin/env bash
# kestrel-capture's replay backend on the real topics (capture issue, "What it must show"):
#  1. a TUM folder rendered by the simulator (frame 20 damaged on purpose) replayed with its
#     ground truth as odometry and recorded with --record-dir: every good frame bit-exact at its
#     stamp with its intrinsics, every pose at its stamp, the damaged frame counted in health;
#  2. the recording replayed: the same frames, stamps and poses again (a lossless round trip);
#  3. stepped replay fed "1" and "2" on stdin: exactly the first three frames;
#  4. looped replay at twice the recorded speed with shifted stamps: it loops, `kestrel topic echo`
#     shows the intrinsics and wall-clock stamps (`kestrel topic hz` prints the rate), SIGINT exits 0.
set -uo pipefail
bin=${KESTREL_BIN_DIR:?run through ctest}
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
cap=""
cleanup() {
  [ -n "$cap" ] && kill -INT "$cap" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
fail=0
# The generated frames are the D455's 848x480 (config/capture.yaml's TUM camera is TUM's 640x480).
d455=(--set replay.tum.camera.width=848 --set replay.tum.camera.height=480 --set replay.tum.camera.fx=426
      --set replay.tum.camera.fy=426 --set replay.tum.camera.cx=424 --set replay.tum.camera.cy=240)

"$bin/kestrel-test-capture-tum" --out "$tmp/tum" --frames 45 --corrupt 20 || exit 1

echo "== 1. TUM replay with ground-truth odometry, recorded"
"$bin/kestrel" launch "$here/replay_check.yaml" --arg dir="$tmp/tum" --arg expect="$tmp/tum" \
  --arg record="$tmp/rec" --arg skipped=1 || fail=1
rows=$(grep -vc '^#' "$tmp/rec/depth.csv")
[ "$rows" = 44 ] && echo "ok   recording holds 44 frames" || { echo "FAIL recording holds $rows frames, not 44"; fail=1; }

echo "== 2. replay of the recording"
"$bin/kestrel" launch "$here/replay_check.yaml" --arg dir="$tmp/rec" --arg expect="$tmp/tum" \
  --arg record="" --arg skipped=0 || fail=1

echo "== 3. stepped replay: 1 + 2 frames from stdin"
printf '1\n2\n' | "$bin/kestrel-capture" "${d455[@]}" --set replay.path="$tmp/tum" --set replay.pacing=stepped \
  --set replay.wait_for_subscriber_s=10 &
cap=$!
"$bin/kestrel-test-capture-check" --expect "$tmp/tum" --first 3 --quiet-s 1.5 || fail=1
kill -INT "$cap"; wait "$cap"; rc=$?; cap=""
[ "$rc" = 0 ] && echo "ok   stepped kestrel-capture stopped cleanly" || { echo "FAIL stepped kestrel-capture exit $rc"; fail=1; }

echo "== 4. looped replay at 2x, shifted stamps"
"$bin/kestrel-capture" --set replay.path="$tmp/rec" --set replay.loop=true --set replay.rate_factor=2 \
  --set replay.stamps=shifted > "$tmp/loop.log" 2>&1 &
cap=$!
# The rate on the wall clock is printed, not judged (a shared machine: durations are never asserted;
# the exact schedule at 1x, 2x, 0.5x, 3x is test_capture's ReplayTum.FasterAndSlowerRates). Asked:
# 2 x 30 Hz less the damaged frame the recording lacks (one in 45) = 58.7 Hz.
out=$("$bin/kestrel" topic hz camera/depth/image_rect_raw --duration 3 2>&1)
echo "     $(tail -n 1 <<<"$out")   (asked: 58.7 Hz)"
out=$("$bin/kestrel" topic echo camera/depth/camera_info --once --timeout 10 2>&1)
grep -q '^width: 848$' <<<"$out" && grep -q '^k: \[426, 0, 424, 0, 426, 240, 0, 0, 1\]$' <<<"$out" &&
  echo "ok   camera_info 848 wide with fx=fy=426" || { echo "FAIL camera_info:"; echo "$out"; fail=1; }
sec=$(sed -nE 's/^ *sec: ([0-9]+)$/\1/p' <<<"$out" | head -n 1)
now=$(date +%s)
# Recorded stamps are from 2011; shifted ones are the wall clock when each frame is due.
if [ -n "$sec" ] && [ $((now - sec)) -le 60 ] && [ $((sec - now)) -le 60 ]; then
  echo "ok   shifted stamps are wall-clock time ($sec, now $now)"
else
  echo "FAIL stamp sec '$sec' is not the wall clock ($now)"; fail=1
fi
kill -INT "$cap"; wait "$cap"; rc=$?; cap=""
sed 's/^/     /' "$tmp/loop.log" | tail -n 4
[ "$rc" = 0 ] && echo "ok   looping kestrel-capture stopped cleanly" || { echo "FAIL looping kestrel-capture exit $rc"; fail=1; }
published=$(sed -nE 's/.*published ([0-9]+) frames.*/\1/p' "$tmp/loop.log")
if grep -q "starts pass 2" "$tmp/loop.log" && [ -n "$published" ] && [ "$published" -gt 44 ]; then
  echo "ok   it looped: $published frames published from a 44-frame recording"
else
  echo "FAIL no second pass ($published frames published)"; fail=1
fi
exit $fail
