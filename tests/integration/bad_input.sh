#!/usr/bin/env bash
# Bad input to the runtime and the CLI: each gets one clear line and a non-zero exit,
# never a crash or a hang.
set -uo pipefail
bin=${KESTREL_BIN_DIR:?}
here=$(cd "$(dirname "$0")" && pwd)
. "$here/wait.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"; [ -n "${bg:-}" ] && kill "$bg" 2>/dev/null; [ -n "${second:-}" ] && kill "$second" 2>/dev/null' EXIT
fail=0

check() {  # check NAME EXPECTED_CODE REGEX COMMAND...
  local name=$1 want=$2 regex=$3
  shift 3
  local out code
  out=$(timeout 30 "$@" 2>&1)
  code=$?
  local lines
  lines=$(grep -c . <<<"$out")
  if [ "$code" = "$want" ] && grep -Eq -- "$regex" <<<"$out"; then
    echo "ok   $name (exit $code): $(grep -E -- "$regex" <<<"$out" | head -n 1)"
    if [ "$lines" -gt 1 ] && [ "${ONE_LINE:-1}" = 1 ]; then
      echo "FAIL $name printed $lines lines, not one:"; echo "$out" | sed 's/^/     /'; fail=1
    fi
  else
    echo "FAIL $name: exit $code (want $want), output:"
    echo "$out" | sed 's/^/     /'
    fail=1
  fi
}

cfg=$here/config/test_params.yaml
{ cat "$cfg"; echo "rate_hzz: 5.0"; } >"$tmp/typo.yaml"
check "unknown config key" 2 "^kestrel-test-params: $tmp/typo.yaml: unknown key 'rate_hzz'$" \
  "$bin/kestrel-test-params" --config "$tmp/typo.yaml"
grep -v '^label:' "$cfg" >"$tmp/missing.yaml"
check "missing config key" 2 "^kestrel-test-params: $tmp/missing.yaml: missing key 'label' \(expected string\)$" \
  "$bin/kestrel-test-params" --config "$tmp/missing.yaml"
check "ill-typed override" 2 "^kestrel-test-params: $cfg: key 'rate_hz': expected double, got 'fast'$" \
  "$bin/kestrel-test-params" --config "$cfg" --set rate_hz=fast
check "out-of-range value" 2 "key 'rate_hz': expected a double in \[0.1, 1000\], got 0$" \
  "$bin/kestrel-test-params" --config "$cfg" --set rate_hz=0
check "override of an unknown key" 2 "^kestrel-test-params: --set limits.cnt: unknown key \(not in $cfg\)$" \
  "$bin/kestrel-test-params" --config "$cfg" --set limits.cnt=4
check "missing config file" 2 "^kestrel-test-params: /nonexistent.yaml: cannot read the file \(missing or unreadable\)$" \
  "$bin/kestrel-test-params" --config /nonexistent.yaml
printf 'rate_hz: [1, 2\n' >"$tmp/broken.yaml"
check "malformed YAML" 2 "^kestrel-test-params: $tmp/broken.yaml: not valid YAML at line" \
  "$bin/kestrel-test-params" --config "$tmp/broken.yaml"
check "bad domain id" 2 "domain id 'x' is not an integer" "$bin/kestrel-test-params" --config "$cfg" --domain x
check "unknown DDS profile" 3 "DDS profile 'pigeon': .*pigeon.xml does not exist" \
  "$bin/kestrel-test-params" --config "$cfg" --dds-profile pigeon

"$bin/kestrel-test-params" --config "$cfg" >"$tmp/first.log" 2>&1 &
bg=$!
# It holds the instance lock once it says it started.
wait_for 30 "the first instance to start" has_line "$tmp/first.log" "\] info: started" || fail=1
check "second instance on this host" 3 "another 'test-params' is already running on this host .*pid $bg" \
  "$bin/kestrel-test-params" --config "$cfg"
# Under another name it runs beside the first: both report running on system/health (so each
# has seen the other's health and neither yielded), and it stops cleanly when told.
"$bin/kestrel-test-params" --config "$cfg" --name test-params-2 >"$tmp/second.log" 2>&1 &
second=$!
both_running() {
  local t
  t=$("$bin/kestrel" top --once --wait 1 2>&1)
  grep -Eq "^test-params +.* running" <<<"$t" && grep -Eq "^test-params-2 +.* running" <<<"$t"
}
if wait_for 30 "kestrel top to list test-params and test-params-2 running" both_running; then
  kill -INT "$second"
  wait "$second"
  code=$?
  second=
  if [ "$code" = 0 ]; then
    echo "ok   second instance under another name runs beside the first, stops cleanly on SIGINT"
  else
    echo "FAIL second instance under another name: exit $code on SIGINT:"; sed 's/^/     /' "$tmp/second.log"; fail=1
  fi
else
  kill "$second" 2>/dev/null
  echo "FAIL second instance under another name:"; sed 's/^/     /' "$tmp/second.log"; fail=1
fi
kill -INT "$bg"
wait "$bg"
bg_code=$?
bg=
[ "$bg_code" = 0 ] && echo "ok   first instance stopped cleanly on SIGINT" || { echo "FAIL first instance exit $bg_code on SIGINT"; fail=1; }

check "unknown topic on the CLI" 2 "^kestrel topic echo: unknown topic 'vehicle/odometri' \(registry topics: " \
  "$bin/kestrel" topic echo vehicle/odometri --once
check "unknown topic for hz" 2 "^kestrel topic hz: unknown topic 'nope'" "$bin/kestrel" topic hz nope

cat >"$tmp/missing_bin.yaml" <<'YAML'
processes:
  - {name: ghost, command: [kestrel-no-such-component]}
YAML
check "launch file naming a missing binary" 2 \
  "^kestrel launch: $tmp/missing_bin.yaml: process 'ghost': binary 'kestrel-no-such-component' not found in .* or PATH" \
  "$bin/kestrel" launch "$tmp/missing_bin.yaml"
check "launch file that does not exist" 2 "^kestrel launch: /nonexistent/launch.yaml: cannot read the file" \
  "$bin/kestrel" launch /nonexistent/launch.yaml
printf 'processes:\n  - {name: a, comand: [true]}\n' >"$tmp/typo_launch.yaml"
check "launch file with a misspelt key" 2 "^kestrel launch: $tmp/typo_launch.yaml: missing key 'processes\[0\].command'" \
  "$bin/kestrel" launch "$tmp/typo_launch.yaml"
ONE_LINE=0 check "launch stops all when a required process dies" 1 \
  "required process 'dies' \(pid [0-9]+\) exited with code 5; stopping all" \
  "$bin/kestrel" launch "$here/launch/required_dies.yaml" --arg tests_dir="$here"
exit $fail
