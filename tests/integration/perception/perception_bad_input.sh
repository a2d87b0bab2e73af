#!/usr/bin/env bash
# kestrel-perception and bad input at the process level (perception issue, "Bad input"):
#  1. configuration errors stop start-up: exit 2 and one line naming the key (a range, a
#     cross-field rule, an unknown choice, an unknown key in the file, a --set of a missing key);
#  2. while running, kestrel-test-perception-poke sends images before any camera_info, corrupt
#     images, NaN odometry, stamps going backwards, an odometry pause, unusable intrinsics, and
#     good frames between them; it judges perception's health counters, last_error and outputs;
#  3. the process is still running afterwards and stops cleanly on SIGTERM (exit 0).
set -uo pipefail
bin=${KESTREL_BIN_DIR:?}
src=${KESTREL_SOURCE_DIR:?}
. "$(cd "$(dirname "$0")/.." && pwd)/checks.sh"

echo "== configuration errors stop start-up, naming the key"
cp "$src/config/perception.yaml" "$tmp/unknown_key.yaml"
printf 'classify_extra: 1\n' >> "$tmp/unknown_key.yaml"
check_config() {  # key-to-find, then the arguments
  local key=$1; shift
  refused_naming "$key" "$*" timeout 20 "$bin/kestrel-perception" --name perception-config-test "$@"
}
check_config "classify.votes_rel" --set classify.votes_rel=1.5
check_config "cluster.eps_m" --set cluster.eps_m=0.05
check_config "tracking.association" --set tracking.association=nearest
check_config "camera.rpy_rad" --set "camera.rpy_rad=[0.0, 0.0]"
check_config "classify_extra" --config "$tmp/unknown_key.yaml"
check_config "no_such_key" --set no_such_key=1

echo "== bad input while running"
"$bin/kestrel-perception" > "$tmp/perception.log" 2>&1 &
pid=$!
"$bin/kestrel-test-perception-poke" || fail=1
still_running $pid kestrel-perception

echo "== SIGTERM: clean stop"
stops_cleanly $pid
grep -q "at exit:" "$tmp/perception.log" && ok "$(grep -o 'at exit:.*' "$tmp/perception.log" | head -c 300)" || bad "no exit summary in the log"
finish kestrel-perception "$tmp/perception.log"
