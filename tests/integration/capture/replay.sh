#!/usr/bin/env bash
# kestrel-capture's replay backend on the real topics (capture issue, "What it must show"):
#  1. a TUM folder rendered by the simulator (frame 20 damaged on purpose) replayed with its
#     ground truth as odometry and recorded with --record-dir: every good frame bit-exact at its
#     stamp with its intrinsics, every pose at its stamp, the damaged frame counted in health;
#  2. the recording replayed: the same frames, stamps and poses again (a lossless round trip);
#  3. stepped replay fed "1" and "2" on stdin: exactly the first three frames;
#  4. looped replay at twice the recorded speed with shifted stamps: `kestrel topic hz` sees about
#     60 Hz, `kestrel topic echo` the intrinsics and stamps from the wall clock; SIGINT exits 0.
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
  --set replay.stamps=shifted &
cap=$!
out=$("$bin/kestrel" topic hz camera/depth/image_rect_raw --duration 4 2>&1)
last=$(tail -n 1 <<<"$out")
echo "$last"
rate=$(sed -nE 's/.*rate ([0-9.]+) Hz.*/\1/p' <<<"$last")
# 30 Hz recorded, played at 2x; the recording lacks the damaged frame (one in 45).
if [ -n "$rate" ] && awk -v r="$rate" 'BEGIN { exit !(r >= 50 && r <= 66) }'; then
  echo "ok   depth at $rate Hz (2 x 30 Hz, one frame in 45 missing)"
else
  echo "FAIL depth rate '$rate' is not about 60 Hz"; fail=1
fi
out=$("$bin/kestrel" topic echo camera/depth/camera_info --once --timeout 10 2>&1)
grep -q '^width: 848$' <<<"$out" && grep -q '^k: \[426, 0, 424, 0, 426, 240, 0, 0, 1\]$' <<<"$out" &&
  echo "ok   camera_info 848 wide with fx=fy=426" || { echo "FAIL camera_info:"; echo "$out"; fail=1; }
sec=$(sed -nE 's/^ *sec: ([0-9]+)$/\1/p' <<<"$out" | head -n 1)
now=$(date +%s)
if [ -n "$sec" ] && [ $((now - sec)) -le 5 ] && [ $((sec - now)) -le 5 ]; then
  echo "ok   shifted stamps are wall-clock time ($sec, now $now)"
else
  echo "FAIL stamp sec '$sec' is not near now ($now)"; fail=1
fi
kill -INT "$cap"; wait "$cap"; rc=$?; cap=""
[ "$rc" = 0 ] && echo "ok   looping kestrel-capture stopped cleanly" || { echo "FAIL looping kestrel-capture exit $rc"; fail=1; }
exit $fail
