# Shared by the recording tests: paths, a private folder, processes started and stopped by pid,
# and waits on conditions (a line in a log, a process ending), never on a fixed time.
set -u
bin=${KESTREL_BIN_DIR:?set KESTREL_BIN_DIR to the build bin directory}
src=${KESTREL_SOURCE_DIR:?}
modules=$src/tests/js/node_modules
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$(mktemp -d /tmp/kestrel_rec_test.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
  [ "${KEEP_WORK:-0}" = 1 ] || rm -rf "$work"
}
trap cleanup EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ok() { echo "ok   $*"; }

# wait_for_line FILE TEXT SECONDS: until FILE has a line containing TEXT (1 on timeout).
wait_for_line() {
  local file=$1 text=$2 deadline=$((SECONDS + $3))
  until grep -q -- "$text" "$file" 2>/dev/null; do
    [ $SECONDS -ge $deadline ] && return 1
    sleep 0.05
  done
}

# wait_exit PID SECONDS: until the process has ended; its exit code (124 on timeout, after SIGINT).
wait_exit() {
  local pid=$1 deadline=$((SECONDS + $2))
  while kill -0 "$pid" 2>/dev/null; do
    if [ $SECONDS -ge $deadline ]; then kill -INT "$pid"; wait "$pid"; return 124; fi
    sleep 0.05
  done
  wait "$pid"
}

# start_sim PORT_BASE: the simulator (depth, camera info, truth, obstacles) on this test's domain.
start_sim() {
  "$bin/kestrel-sim" --scenario crossing --set "link.bind_port=$1" --set "link.remote_port=$(($1 + 1))" \
    >"$work/sim.log" 2>&1 &
  sim_pid=$!
  pids+=("$sim_pid")
  wait_for_line "$work/sim.log" "started (vehicle" 30 || { fail "the simulator did not start"; cat "$work/sim.log"; exit 1; }
}
stop_sim() { kill -INT "$sim_pid"; wait "$sim_pid"; }

# messages FILE: the message count bag info gives.
messages() { "$bin/kestrel" bag info "$1" | sed -n 's/^Messages: *\([0-9]*\).*/\1/p'; }
