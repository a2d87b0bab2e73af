#!/usr/bin/env bash
# One closed-loop flight of the whole stack, exactly as tools/demo runs it (config/launch/
# sim_flight.yaml: recorder, sim, fc_bridge, perception, map, planner, mission), judged twice: by the
# mission's own report and, independently, by kestrel-test-truth-judge reading sim/truth; and its
# flight.mcap checked by independent readers (tests/integration/recording/check_recording.js):
# summary and indexes valid, every message decoded with its channel's schema, and per topic as
# many messages as the publishers counted on their side.
#   flight.sh NAME SCENARIO SEED EXPECT HOVER_S FC_PORT BRIDGE_PORT [judge options...]
# EXPECT is goal or hold (see truth_judge.cpp). Output: $KESTREL_BINARY_DIR/e2e/NAME/.
set -u
name=$1 scenario=$2 seed=$3 expect=$4 hover_s=$5 fc_port=$6 bridge_port=$7
shift 7
bin=${KESTREL_BIN_DIR:?} src=${KESTREL_SOURCE_DIR:?}
out=${KESTREL_BINARY_DIR:?}/e2e/$name
rm -rf "$out"
mkdir -p "$out"

"$bin/kestrel-test-truth-judge" --expect "$expect" --json "$out/verdict.json" --timeout 300 "$@" \
  >"$out/judge.log" 2>&1 &
judge=$!
"$bin/kestrel" launch "$src/config/launch/sim_flight.yaml" --arg "scenario=$scenario" --arg "seed=$seed" \
  --arg "report_dir=$out" --arg "fc_port=$fc_port" --arg "bridge_port=$bridge_port" --arg "hover_s=$hover_s" \
  2>&1 | tee "$out/launch.log"
launch_rc=${PIPESTATUS[0]}

# The judge stops by itself once the vehicle has landed; give it a moment, then make it give up.
for _ in $(seq 1 50); do kill -0 $judge 2>/dev/null || break; sleep 0.2; done
kill -INT $judge 2>/dev/null
wait $judge
judge_rc=$?
echo "--- sim/truth judge"
cat "$out/judge.log"
report=$(ls "$out"/*/report.md 2>/dev/null | head -1)
[ -n "$report" ] && { echo "--- mission report $report"; cat "$report"; }
recording=$(ls "$out"/*/flight.mcap 2>/dev/null | head -1)
recording_rc=1
if [ -n "$recording" ]; then
  echo "--- recording $recording"
  "$bin/kestrel" bag info --verify "$recording" && grep -q "Recording: \[flight.mcap\]" "$report" &&
    node "$src/tests/integration/recording/check_recording.js" "$recording" "$src/tests/js/node_modules" \
      --publisher-counts --json "$out/recording_check.json" \
      --expect-topics camera/depth/image_rect_raw,vehicle/odometry,perception/obstacles,planner/trajectory,sim/truth
  recording_rc=$?
fi

fail=0
if [ "$launch_rc" != 0 ]; then echo "FAIL: the mission did not succeed (launch exit $launch_rc)"; fail=1; fi
if [ "$judge_rc" != 0 ]; then echo "FAIL: sim/truth judge: $(cat "$out/verdict.json" 2>/dev/null || echo no verdict)"; fail=1; fi
if [ "$recording_rc" != 0 ]; then echo "FAIL: the flight's recording (${recording:-no flight.mcap}), see above"; fail=1; fi
[ $fail = 0 ] && echo "PASS: $name"
exit $fail
