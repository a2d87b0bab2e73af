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
tmp=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$tmp"' EXIT
fail=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; fail=1; }

echo "== configuration errors stop start-up, naming the key"
cp "$src/config/perception.yaml" "$tmp/unknown_key.yaml"
printf 'classify_extra: 1\n' >> "$tmp/unknown_key.yaml"
check_config() {  # key-to-find, then the arguments
  local key=$1; shift
  local err code lines
  err=$(timeout 20 "$bin/kestrel-perception" --name perception-config-test "$@" 2>&1 >/dev/null)
  code=$?
  lines=$(grep -c . <<<"$err")
  if [ "$code" -eq 2 ] && [ "$lines" -eq 1 ] && grep -qF "$key" <<<"$err"; then
    ok "$*: exit 2, one line: $err"
  else
    bad "$*: exit $code, $lines lines (want 2, 1 naming $key): $err"
  fi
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
if kill -0 $pid 2>/dev/null; then ok "kestrel-perception still running"; else bad "kestrel-perception died"; fi

echo "== SIGTERM: clean stop"
kill -TERM $pid
wait $pid
code=$?
[ "$code" -eq 0 ] && ok "exit code 0" || bad "exit code $code"
grep -q "at exit:" "$tmp/perception.log" && ok "$(grep -o 'at exit:.*' "$tmp/perception.log" | head -c 300)" || bad "no exit summary in the log"
[ $fail -eq 0 ] || { echo "--- kestrel-perception log"; cat "$tmp/perception.log"; }
exit $fail
