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
expect "topic hz reports a bandwidth" "$last" 'bandwidth 0\.[0-9]+ MB/s'
# What hz measured must agree with itself, whatever the machine's load: its bandwidth over its
# rate is the bytes of one sample, 64 x 48 x 2 = 6144 pixel bytes plus under 160 of CDR and header,
# give or take the rounding of the two decimals it prints (0.005 MB/s over the rate). The rate
# itself (30 Hz sent) is printed, not judged.
rate=$(sed -nE 's/.*rate ([0-9.]+) Hz.*/\1/p' <<<"$last")
bw=$(sed -nE 's/.*bandwidth ([0-9.]+) MB\/s.*/\1/p' <<<"$last")
samples=$(sed -nE 's/.*\(([0-9]+) samples\).*/\1/p' <<<"$last")
if per_sample=$(awk -v r="${rate:-0}" -v bw="${bw:-0}" -v n="${samples:-0}" 'BEGIN {
      if (r <= 0 || n < 2) exit 1
      b = bw * 1e6 / r; slack = 0.005e6 / r; printf "%.0f", b
      exit !(b >= 6144 - slack && b <= 6144 + 160 + slack) }'); then
  echo "ok   topic hz: $samples samples at $rate Hz, $bw MB/s: $per_sample bytes a sample (6144 + header)"
else
  echo "FAIL topic hz: rate '$rate' Hz, bandwidth '$bw' MB/s, $samples samples: ${per_sample:-no} bytes a sample, not 6144 + header"
  fail=1
fi

out=$("$bin/kestrel" top --once --wait 3 2>&1)
expect "top lists the component as running" "$out" "^test-image-pub +$host +[0-9]+ running"
exit $fail
