# Sourced by the integration test scripts that judge a process line by line ("ok ..." or
# "FAIL ..."; the script's exit code is 0 only if nothing failed). Sets up:
#   $tmp        a scratch directory, removed at exit (every background job is killed first)
#   ok WHAT     prints "ok   WHAT"
#   bad WHAT    prints "FAIL WHAT" and marks the run failed (fail=1)
#   refused_naming KEY LABEL COMMAND [ARGS...]
#               COMMAND must refuse to start: exit code 2 and one line on stderr naming KEY
#   still_running PID NAME
#               the process PID (called NAME) is still alive
#   stops_cleanly PID
#               SIGTERM to PID; it must exit 0
#   finish NAME LOG
#               prints LOG (NAME's log) if anything failed, and exits with the verdict

tmp=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$tmp"' EXIT
fail=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; fail=1; }

refused_naming() {
  local key=$1 label=$2
  shift 2
  local err code lines
  err=$("$@" 2>&1 >/dev/null)
  code=$?
  lines=$(grep -c . <<<"$err")
  if [ "$code" -eq 2 ] && [ "$lines" -eq 1 ] && grep -qF -- "$key" <<<"$err"; then
    ok "$label: exit 2, one line: $err"
  else
    bad "$label: exit $code, $lines lines (want 2, 1 naming $key): $err"
  fi
}

still_running() {
  if kill -0 "$1" 2>/dev/null; then ok "$2 still running"; else bad "$2 died"; fi
}

stops_cleanly() {
  local code
  kill -TERM "$1"
  wait "$1"
  code=$?
  if [ "$code" -eq 0 ]; then ok "exit code 0"; else bad "exit code $code"; fi
}

finish() {
  [ $fail -eq 0 ] || { echo "--- $1 log"; cat "$2"; }
  exit $fail
}
