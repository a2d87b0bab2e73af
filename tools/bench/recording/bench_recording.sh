#!/usr/bin/env bash
# The recording benchmark (issue 22; not a test: real-time flights, a few minutes).
#   tools/bench/recording/bench_recording.sh [--out DIR] [--scenario crossing] [--seed 1] [--domain 190]
# 1. The demo's flight (config/launch/sim_flight.yaml) three times, recorded with depth in zstd,
#    lz4 and uncompressed chunks: per topic the messages its publishers sent (their own counts, from
#    their final system/health: tests/integration/recording/check_recording.js) against those the
#    recorder wrote; payload MB/s written; the recorder's CPU (s per s of flight) and peak RSS; the
#    file's size.
# 2. The zstd flight's messages re-written with each compression (kestrel bag recover
#    --compression): the sizes of the same content, and how long the re-write took.
# 3. Playback: kestrel play of the zstd flight into kestrel record: how late each message went out
#    (the player's own measure) and how far each message's time in the new recording is from its
#    time in the flight (both from their file's first message), p50 / p99.
# Writes DIR/recording.json (default: tools/bench/recording/results/recording.json).
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
bin=${KESTREL_BIN_DIR:-$root/build/bin}
modules=$root/tests/js/node_modules
checks=$root/tests/integration/recording
out=$root/tools/bench/recording/results
scenario=crossing seed=1 domain=190
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --scenario) scenario=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    *) echo "bench_recording.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[ -d "$modules/@mcap/core" ] || { echo "bench_recording.sh: run npm ci --prefix tests/js first" >&2; exit 2; }
work=$(mktemp -d /tmp/kestrel_bench_recording.XXXXXX)  # kept: the flights, recordings and logs
echo "[bench] working in $work"
mkdir -p "$out"
export ROS_DOMAIN_ID=$domain
load_before=$(cut -d' ' -f1-3 /proc/loadavg)

for c in zstd lz4 none; do
  echo "[bench] flight $scenario seed $seed recorded in $c chunks"
  "$bin/kestrel" launch "$root/config/launch/sim_flight.yaml" --arg "scenario=$scenario" --arg "seed=$seed" \
    --arg "report_dir=$work/$c" --arg "record_compression=$c" --arg "record_stats=$work/$c/recorder.json" \
    --arg fc_port=28580 --arg bridge_port=28540 >"$work/$c.log" 2>&1 || echo "[bench] the $c flight did not succeed (see its counts)"
  node "$checks/check_recording.js" "$work/$c/${scenario}_seed$seed/flight.mcap" "$modules" --publisher-counts \
    --json "$work/$c/counts.json" >"$work/$c/check.log" || echo "[bench] $c: the recording check failed (see recording.json)"
done

flight=$work/zstd/${scenario}_seed$seed/flight.mcap
for c in zstd lz4 none; do
  start=$(date +%s.%N)
  "$bin/kestrel" bag recover "$flight" -o "$work/rewrite_$c.mcap" --compression "$c" >/dev/null
  end=$(date +%s.%N)
  echo "{\"bytes\": $(stat -c %s "$work/rewrite_$c.mcap"), \"seconds\": $(echo "$end - $start" | bc)}" >"$work/rewrite_$c.json"
done

echo "[bench] playback of the zstd flight"
n=$("$bin/kestrel" bag info "$flight" | sed -n 's/^Messages: *\([0-9]*\).*/\1/p')
"$bin/kestrel" record -o "$work/played.mcap" --compression none --max-messages "$n" >"$work/played.log" 2>&1 &
rec=$!
until grep -q "kestrel record: recording" "$work/played.log"; do sleep 0.05; done
"$bin/kestrel" play "$flight" --wait-for-subscribers 30 --stats "$work/play.json" >"$work/play.log" 2>&1
for _ in $(seq 1 600); do kill -0 $rec 2>/dev/null || break; sleep 0.1; done
kill -INT $rec 2>/dev/null || true
wait $rec || true
node "$checks/compare_recordings.js" "$flight" "$work/played.mcap" "$modules" --same-time-ms 50 \
  --timing-json "$work/timing.json" >"$work/compare.log" || echo "[bench] the played recording differs ($work/compare.log)"

node - "$work" "$out/recording.json" "$scenario" "$seed" "$load_before" "$(cut -d' ' -f1-3 /proc/loadavg)" <<'EOF'
const fs = require('fs');
const [work, file, scenario, seed, loadBefore, loadAfter] = process.argv.slice(2);
const read = (f) => JSON.parse(fs.readFileSync(`${work}/${f}`, 'utf8'));
const flights = {};
for (const c of ['zstd', 'lz4', 'none']) {
  const r = read(`${c}/recorder.json`);
  const counts = read(`${c}/counts.json`).publishers;
  const topics = {};
  let published = 0, written = 0;
  for (const [topic, t] of Object.entries(r.topics)) {
    const name = topic.replace(/^\/[^/]+\//, '');
    if (t.received === 0) continue;
    // A publisher without a final health in the recording (killed, or outliving the recorder) has
    // no count to compare with.
    const p = counts[name] && !counts[name].unchecked ? counts[name].published : null;
    topics[name] = { published: p, written: t.written, lost: p === null ? null : p - t.written, bytes: t.bytes };
    if (p !== null) { published += p; written += t.written; }
  }
  const payload = Object.values(r.topics).reduce((a, t) => a + t.bytes, 0);
  const report = JSON.parse(fs.readFileSync(`${work}/${c}/${scenario}_seed${seed}/report.json`, 'utf8'));
  flights[c] = {
    mission: report.outcome, success: report.success,
    file_bytes: r.file_bytes, payload_bytes: payload, elapsed_s: r.elapsed_s,
    payload_mb_per_s: payload / 1e6 / r.elapsed_s, file_mb_per_s: r.file_bytes / 1e6 / r.elapsed_s,
    recorder_cpu_s_per_s: r.cpu_s / r.elapsed_s, recorder_max_rss_mb: r.max_rss_mb,
    max_queue_mb: r.max_queue_bytes / 1e6, failure: r.failure,
    published_total: published, written_total: written, topics,
  };
}
const rewrite = {};
for (const c of ['zstd', 'lz4', 'none']) rewrite[c] = read(`rewrite_${c}.json`);
const result = {
  command: 'tools/bench/recording/bench_recording.sh',
  date: new Date().toISOString(), scenario, seed: Number(seed),
  load_average_before: loadBefore, load_average_after: loadAfter,
  flights, rewrite_of_the_zstd_flight: rewrite,
  size_ratio_to_uncompressed: { zstd: rewrite.zstd.bytes / rewrite.none.bytes, lz4: rewrite.lz4.bytes / rewrite.none.bytes },
  playback: { player: read('play.json').late_ms, received_vs_recorded_ms: read('timing.json'),
              same_messages: fs.readFileSync(`${work}/compare.log`, 'utf8').trim().split('\n').slice(-1)[0] === 'PASS',
              comparison: fs.readFileSync(`${work}/compare.log`, 'utf8').trim().split('\n').filter((l) => !l.startsWith('ok')) },
};
fs.writeFileSync(file, JSON.stringify(result, null, 1) + '\n');
console.log(JSON.stringify(result, null, 1));
EOF
