#!/usr/bin/env bash
# kestrel-capture's bad input (capture issue, "Bad input"): a folder or setting it cannot use
# stops start-up with one line naming it and exit 2; a replay with damaged frames and index lines
# plays the good frames, names each bad one, and ends normally (exit 0).
#   bad_input.sh <1 if this build has the RealSense backend, else 0>
set -uo pipefail
bin=${KESTREL_BIN_DIR:?run through ctest}
have_realsense=${1:-0}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
# The generated frames are the D455's 848x480 (config/capture.yaml's TUM camera is TUM's 640x480).
d455=(--set replay.tum.camera.width=848 --set replay.tum.camera.height=480 --set replay.tum.camera.fx=426
      --set replay.tum.camera.fy=426 --set replay.tum.camera.cx=424 --set replay.tum.camera.cy=240)

expect_refusal() {  # expect_refusal "<message fragment>" args...
  local want=$1; shift
  out=$("$bin/kestrel-capture" "$@" 2>&1); rc=$?
  if [ "$rc" = 2 ] && [ "$(wc -l <<<"$out")" = 1 ] && grep -qF -- "$want" <<<"$out"; then
    echo "ok   exit 2, one line: $out"
  else
    echo "FAIL expected exit 2 and one line with '$want', got exit $rc:"; echo "$out"; fail=1
  fi
}

expect_refusal "key 'replay.path': empty: give the folder to replay"
expect_refusal "key 'replay.path': replay folder '$tmp/none' does not exist" --set replay.path="$tmp/none"
mkdir -p "$tmp/empty"
expect_refusal "replay folder '$tmp/empty' holds neither depth.txt (TUM layout) nor kestrel_depth.yaml" \
  --set replay.path="$tmp/empty"
printf '# nothing but\nnonsense here\n' > "$tmp/empty/depth.txt"
expect_refusal "$tmp/empty/depth.txt: no usable frame line (1 lines skipped; first: $tmp/empty/depth.txt:2: cannot parse 'nonsense here'" \
  --set replay.path="$tmp/empty"
expect_refusal "key 'realsense.fps': one of 5, 15, 30, 60, 90" --set replay.path="$tmp/empty" --set realsense.fps=45
expect_refusal "replay.rate_factor" --set replay.path="$tmp/empty" --set replay.rate_factor=0
if [ "$have_realsense" = 0 ]; then
  expect_refusal "key 'backend': this build of kestrel-capture has no RealSense backend" --set backend=realsense
fi

"$bin/kestrel-test-capture-tum" --out "$tmp/tum" --frames 8 --corrupt 2,5 > /dev/null || exit 1
rm "$tmp/tum/groundtruth.txt"
expect_refusal "$tmp/tum/groundtruth.txt: cannot open (replay.odometry.publish is true)" \
  --set replay.path="$tmp/tum" --set replay.odometry.publish=true
mkdir -p "$tmp/rec" && printf 'format: kestrel-depth\n' > "$tmp/rec/kestrel_depth.yaml"
expect_refusal "--record-dir: record folder '$tmp/rec' already holds a recording; give a new folder" \
  --set replay.path="$tmp/tum" --record-dir "$tmp/rec"

echo "== damaged frames and index lines are skipped, named and counted; the rest plays"
printf 'not-a-time depth/x.png\n1.0 depth/early.png\n' >> "$tmp/tum/depth.txt"
rm "$tmp/tum/$(sed -n '7p' "$tmp/tum/depth.txt" | cut -d' ' -f2)"  # frame 3 (line 7): file missing
out=$("$bin/kestrel-capture" "${d455[@]}" --set replay.path="$tmp/tum" --set replay.rate_factor=4 2>&1); rc=$?
echo "$out" | sed 's/^/    /'
[ "$rc" = 0 ] && echo "ok   exit 0 at the end of the replay" || { echo "FAIL exit $rc"; fail=1; }
# Frames are on lines 4-11; frame 2 (line 6) was damaged by the generator, frame 3 (line 7) removed here.
for want in "depth.txt:12: cannot parse 'not-a-time depth/x.png'" "depth.txt:13: timestamp 1.0 is not after" \
            "depth.txt:6: $tmp/tum/depth/" "not a PNG file" "depth.txt:7: $tmp/tum/depth/" "no such file" \
            "replay finished; exiting" \
            "published 5 frames, frames_skipped_missing 1, frames_skipped_corrupt 2, index_lines_unparsable 1, index_lines_out_of_order 1"; do
  grep -qF -- "$want" <<<"$out" && echo "ok   says: $want" || { echo "FAIL no line with: $want"; fail=1; }
done
exit $fail
