# Sourced by the integration test scripts: waiting for a condition, never for a fixed time.
#
#   wait_for TIMEOUT_S WHAT COMMAND [ARGS...]
#       runs COMMAND every 0.1 s until it succeeds (returns 0); if it still fails after
#       TIMEOUT_S seconds, prints "FAIL timed out after TIMEOUT_S s waiting for WHAT" and returns 1.
#       The timeout only bounds a broken run: make it generous.
#   has_line FILE REGEX
#       a condition for wait_for: FILE has a line matching the extended REGEX.
#   udp_bound NETNS PORT
#       a condition for wait_for: a UDP socket is bound to PORT in network namespace NETNS.

wait_for() {
  local timeout_s=$1 what=$2
  shift 2
  local deadline=$(($(date +%s%N) + timeout_s * 1000000000))
  until "$@"; do
    if [ "$(date +%s%N)" -ge "$deadline" ]; then
      echo "FAIL timed out after $timeout_s s waiting for $what"
      return 1
    fi
    sleep 0.1
  done
}

has_line() { [ -f "$1" ] && grep -Eq -- "$2" "$1"; }

udp_bound() { ip netns exec "$1" ss -Hlun "sport = :$2" | grep -q .; }
