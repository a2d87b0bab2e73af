#!/usr/bin/env bash
# Run by launch/cli_tools.yaml beside kestrel-test-image-pub: each CLI command must see it.
set -uo pipefail
bin=$1
host=$(hostname)
fail=0
expect() {  # expect NAME OUTPUT REGEX
  if grep -Eq -- "$3" <<<"$2"; then
    echo "ok   $1"
  else
    echo "FAIL $1: no match for /$3/ in:"
    echo "$2" | sed 's/^/     /'
    fail=1
  fi
}

out=$("$bin/kestrel" topic list --wait 3 2>&1)
expect "topic list shows the image topic, its type and publisher host" "$out" \
  "^rt/uav1/camera/depth/image_rect_raw +sensor_msgs/msg/Image +publishers: test-image-pub@$host"
expect "topic list shows the publisher's health" "$out" "^rt/uav1/system/health +kestrel_msgs/msg/Health"

out=$("$bin/kestrel" topic echo camera/depth/image_rect_raw --once --timeout 20 2>&1)
expect "topic echo prints the image fields" "$out" '^encoding: "16UC1"$'
expect "topic echo prints the size it was sent" "$out" '^width: 64$'
expect "topic echo prints the frame id" "$out" '^  frame_id: "frame [0-9]+ fnv [0-9]+"$'

out=$("$bin/kestrel" topic hz rt/uav1/camera/depth/image_rect_raw --duration 4 2>&1)
last=$(tail -n 1 <<<"$out")
expect "topic hz reports a rate" "$last" 'rate [0-9.]+ Hz +jitter [0-9.]+ ms'
rate=$(sed -E 's/.*rate ([0-9.]+) Hz.*/\1/' <<<"$last")
# 30 Hz sent; the check is loose on purpose (a shared, noisy machine), it only proves hz measures.
if awk -v r="$rate" 'BEGIN { exit !(r > 20 && r < 40) }'; then echo "ok   topic hz rate $rate Hz is about 30"; else echo "FAIL topic hz rate $rate"; fail=1; fi
bytes=$((64 * 48 * 2))
expect "topic hz reports a bandwidth" "$last" 'bandwidth 0\.[0-9]+ MB/s'

out=$("$bin/kestrel" top --once --wait 3 2>&1)
expect "top lists the component as running" "$out" "^test-image-pub +$host +[0-9]+ running"
exit $fail
