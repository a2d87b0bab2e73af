#!/usr/bin/env bash
# Run by launch/sim_mavlink.yaml beside kestrel-sim: fly it over MAVLink, and check its depth
# frames, camera_info and truth on DDS.
set -uo pipefail
bin=$1 fc_port=$2 gcs_port=$3
fail=0
echo "== MAVLink: arm, take off to 1.5 m, offboard position setpoints, converge, land"
"$bin/kestrel-test-mavlink-client" --fc-port "$fc_port" --listen-port "$gcs_port" --altitude 1.5 --dx 1.0 || fail=1

# The rate (30 Hz) is not judged here (a shared machine): kestrel-bench-stream-rate measures it.
echo "== depth frames on DDS: 30 in a row, 848x480 16UC1, stamps rising on the physics clock"
physics_hz=$(awk '/^physics_rate_hz:/ { print $2 }' "${KESTREL_SOURCE_DIR:?}/config/sim.yaml")
out=$("$bin/kestrel" topic echo camera/depth/image_rect_raw --count 30 --timeout 10 2>&1)
# One line per frame: sec nanosec height width encoding step bytes.
frames=$(awk '/^    sec: / { s = $2 } /^    nanosec: / { n = $2 } /^height: / { h = $2 } /^width: / { w = $2 }
  /^encoding: / { e = $2 } /^step: / { st = $2 } /^data: / { b = $(NF - 1) } /^---$/ { print s, n, h, w, e, st, b }' <<<"$out")
verdict=$(awk -v physics_hz="$physics_hz" '
  NF == 7 { stamp = $1 + $2 * 1e-9; n++
    if ($3 != 480 || $4 != 848 || $5 != "\"16UC1\"" || $6 != 1696 || $7 != 814080) bad_size++
    if (n > 1) {
      gap = stamp - last; steps = gap * physics_hz
      if (gap <= 0) back++
      else if (steps - int(steps + 0.5) > 0.05 || int(steps + 0.5) - steps > 0.05) off_grid++
    }
    last = stamp }
  END { printf "%d frames, %d not 848x480 16UC1 (step 1696, 814080 bytes), %d not after the previous, %d stamps off the %g Hz physics steps\n",
               n, bad_size, back, off_grid, physics_hz
        exit !(n == 30 && bad_size == 0 && back == 0 && off_grid == 0) }' <<<"$frames")
if [ $? = 0 ]; then
  echo "ok   depth: $verdict"
else
  echo "FAIL depth: $verdict"; echo "$out" | head -n 24 | sed 's/^/     /'
  fail=1
fi
out=$("$bin/kestrel" topic echo camera/depth/camera_info --once --timeout 10 2>&1)
grep -q '^width: 848$' <<<"$out" && grep -q '^k: \[426, 0, 424, 0, 426, 240, 0, 0, 1\]$' <<<"$out" &&
  echo "ok   camera_info 848 wide with fx=fy=426" || { echo "FAIL camera_info:"; echo "$out"; fail=1; }
out=$("$bin/kestrel" topic echo sim/truth --once --timeout 10 2>&1)
grep -q '^scenario: "crossing"$' <<<"$out" && echo "ok   sim/truth from scenario crossing" || { echo "FAIL sim/truth:"; echo "$out" | head; fail=1; }
exit $fail
