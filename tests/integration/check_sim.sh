#!/usr/bin/env bash
# Run by launch/sim_mavlink.yaml beside kestrel-sim: fly it over MAVLink, and count depth frames.
set -uo pipefail
bin=$1 fc_port=$2 gcs_port=$3
fail=0
echo "== MAVLink: arm, take off to 1.5 m, offboard position setpoints, converge, land"
"$bin/kestrel-test-mavlink-client" --fc-port "$fc_port" --listen-port "$gcs_port" --altitude 1.5 --dx 1.0 || fail=1

echo "== depth frames on DDS for 10 s"
out=$("$bin/kestrel" topic hz camera/depth/image_rect_raw --duration 10 2>&1)
last=$(tail -n 1 <<<"$out")
echo "$last"
rate=$(sed -nE 's/.*rate ([0-9.]+) Hz.*/\1/p' <<<"$last")
if [ -n "$rate" ] && awk -v r="$rate" 'BEGIN { exit !(r >= 29 && r <= 31) }'; then
  echo "ok   depth at $rate Hz (30 +/- 1)"
else
  echo "FAIL depth rate '$rate' is not 30 +/- 1 Hz"
  fail=1
fi
out=$("$bin/kestrel" topic echo camera/depth/camera_info --once --timeout 10 2>&1)
grep -q '^width: 848$' <<<"$out" && grep -q '^k: \[426, 0, 424, 0, 426, 240, 0, 0, 1\]$' <<<"$out" &&
  echo "ok   camera_info 848 wide with fx=fy=426" || { echo "FAIL camera_info:"; echo "$out"; fail=1; }
out=$("$bin/kestrel" topic echo sim/truth --once --timeout 10 2>&1)
grep -q '^scenario: "crossing"$' <<<"$out" && echo "ok   sim/truth from scenario crossing" || { echo "FAIL sim/truth:"; echo "$out" | head; fail=1; }
exit $fail
