#!/usr/bin/env bash
# Bad input for bag info, play and record: every case ends with a clear message naming the file
# (and the byte offset where there is one), a non-zero exit, and never a crash (no exit by signal);
# play publishes nothing it could not decode. Files written by @mcap/core (make_files.js), a text
# file, a cut copy, a spoiled chunk, and a recording made on a full disk (an 8 MiB tmpfs; needs root).
source "$(dirname "$0")/lib.sh"
k=$bin/kestrel

# expect NAME EXIT PATTERN -- command...: the exit code and a line of its output matching PATTERN.
expect() {
  local name=$1 want=$2 pattern=$3
  shift 4
  "$@" >"$work/$name.out" 2>&1
  local rc=$?
  if [ "$rc" -ge 128 ]; then fail "$name: killed by signal $((rc - 128))"; cat "$work/$name.out"; return; fi
  if [ "$rc" != "$want" ] || ! grep -Eq -- "$pattern" "$work/$name.out"; then
    fail "$name: exit $rc (want $want), output:"
    cat "$work/$name.out"
    return
  fi
  ok "$name: exit $rc: $(grep -E -m1 -- "$pattern" "$work/$name.out")"
}

for kind in foreign foreign_plain undecodable unknown_encoding unregistered wrong_type; do
  node "$here/make_files.js" "$modules" "$kind" "$work/$kind.mcap" || fail "make_files $kind"
done
expect foreign_info 0 "Messages: +51" -- "$k" bag info --verify "$work/foreign.mcap"

echo "hello, not a recording" >"$work/text.mcap"
expect not_mcap_info 2 "text.mcap: offset 0: not an MCAP file" -- "$k" bag info "$work/text.mcap"
expect not_mcap_play 2 "text.mcap: offset 0: not an MCAP file" -- "$k" play "$work/text.mcap"

cp "$work/foreign.mcap" "$work/v1.mcap"
printf '1' | dd of="$work/v1.mcap" bs=1 seek=5 conv=notrunc status=none
expect wrong_magic 2 "v1.mcap: offset 5: MCAP major version '1' is not supported" -- "$k" bag info "$work/v1.mcap"

head -c 2500 "$work/foreign.mcap" >"$work/cut.mcap"  # inside its chunks (the data ends near 4 KB)
expect truncated_info 1 "cut.mcap: offset [0-9]+: a [A-Za-z ]+ \(0x0[0-9a-f]\) record of [0-9]+ bytes runs past the end of the file" -- \
  "$k" bag info "$work/cut.mcap"
expect truncated_play 2 "cut.mcap: no MCAP magic at the end.*|bag recover" -- "$k" play "$work/cut.mcap"
expect truncated_recover 0 "recovered.mcap: [0-9]+ messages" -- "$k" bag recover "$work/cut.mcap" -o "$work/cut.recovered.mcap"

chunk=$(node "$here/make_files.js" "$modules" corrupt_chunk "$work/crc.mcap" "$work/foreign_plain.mcap")
expect bad_crc_verify 1 "crc.mcap: offset $chunk: chunk CRC 0x[0-9a-f]{8} does not match the recorded 0x[0-9a-f]{8}" -- \
  "$k" bag info --verify "$work/crc.mcap"
expect bad_crc_play 2 "crc.mcap: offset $chunk: chunk CRC 0x[0-9a-f]{8} does not match.*playback stopped there" -- \
  "$k" play "$work/crc.mcap" --rate 100
chunk=$(node "$here/make_files.js" "$modules" corrupt_chunk "$work/zstd.mcap" "$work/foreign.mcap")
expect bad_zstd 1 "zstd.mcap: offset $chunk: chunk cannot be decompressed: zstd:" -- "$k" bag info --verify "$work/zstd.mcap"

expect unknown_encoding 2 "unknown_encoding.mcap: offset [0-9]+: channel [0-9]+ \(/uav1/vehicle/odometry\): unknown schema encoding 'protobuf'" -- \
  "$k" play "$work/unknown_encoding.mcap"
expect unregistered 2 "unregistered.mcap: offset [0-9]+: channel [0-9]+ \(/uav1/not/a/topic\): not a topic of Kestrel's registry" -- \
  "$k" play "$work/unregistered.mcap"
expect wrong_type 2 "wrong_type.mcap: offset [0-9]+: .*recorded as geometry_msgs/msg/PoseStamped, but the registry's type of vehicle/odometry is nav_msgs/msg/Odometry" -- \
  "$k" play "$work/wrong_type.mcap"
grep -q "nothing published" "$work/unknown_encoding.out" || fail "unknown_encoding: play must say nothing was published"

# A message that does not decode is named (file, chunk offset, position) and not published: a
# recorder listening to the playback gets the two good ones (it stops at two), and they decode.
"$k" record -o "$work/heard.mcap" --topics vehicle/odometry --max-messages 2 >"$work/heard.log" 2>&1 &
heard=$!
pids+=("$heard")
wait_for_line "$work/heard.log" "kestrel record: recording" 30 || fail "the listening recorder did not start"
expect undecodable 1 "undecodable.mcap: offset [0-9]+: message at \+[0-9]+ of the chunk's records on vehicle/odometry does not decode as nav_msgs/msg/Odometry; not published" -- \
  "$k" play "$work/undecodable.mcap" --wait-for-subscribers 20
wait_exit "$heard" 20 || fail "undecodable: the listener did not hear 2 messages"
[ "$(messages "$work/heard.mcap")" = 2 ] && node "$here/check_recording.js" "$work/heard.mcap" "$modules" >/dev/null &&
  ok "undecodable: the listener heard the 2 good messages, both decode" ||
  fail "undecodable: the listener heard $(messages "$work/heard.mcap") messages, or one does not decode"

# A disk that fills up mid-recording: an 8 MiB tmpfs, uncompressed depth (814 KB a frame) in 1 MiB chunks.
if [ "$(id -u)" = 0 ]; then
  mkdir -p "$work/small"
  mount -t tmpfs -o size=8m tmpfs "$work/small"
  start_sim 27600
  expect full_disk 4 "small/flight.mcap: offset [0-9]+: disk full .*the file is complete and readable \([1-9][0-9]* messages" -- \
    "$k" record -o "$work/small/flight.mcap" --compression none --chunk-size 1 --duration 30
  stop_sim
  expect full_disk_verify 0 "Verified: +every chunk" -- "$k" bag info --verify "$work/small/flight.mcap"
  umount "$work/small"
else
  echo "skip full disk: mounting a small tmpfs needs root"
fi
[ $failures = 0 ] && echo "PASS: bad input" || { echo "$failures failures"; exit 1; }
