#!/usr/bin/env bash
# Drone and ground station as two hosts: two network namespaces joined by a veth pair with
# their own addresses. A publisher in one and a subscriber in the other must find each other
# and exchange samples, once with simple (multicast) discovery and once through a Fast DDS
# discovery server. That the server is really what introduces them is checked the other way
# round: pointed at a server that is not running, the two must NOT find each other (Fast DDS
# ignores ROS_DISCOVERY_SERVER silently if a participant is not made a client); that check counts
# only if both sides ran and said they waited for the other in vain.
# Every step waits for a condition (a log line, a bound port), never for a fixed time.
# Exit 77 (ctest: skipped) with the reason where namespaces cannot be made.
set -uo pipefail
bin=${KESTREL_BIN_DIR:?}
here=$(cd "$(dirname "$0")" && pwd)
. "$here/wait.sh"
tag=$$
ns_a=kestrel_a_$tag
ns_b=kestrel_b_$tag
va=kva$tag
vb=kvb$tag

if [ "$(id -u)" != 0 ] || ! command -v ip >/dev/null; then
  echo "SKIP: network namespaces need root and iproute2 (ip)"
  exit 77
fi
cleanup() {
  ip netns del "$ns_a" 2>/dev/null
  ip netns del "$ns_b" 2>/dev/null
  [ -n "${server_pid:-}" ] && kill "$server_pid" 2>/dev/null
  [ -n "${first:-}" ] && kill "$first" 2>/dev/null
  rm -rf "$logs"
}
logs=$(mktemp -d)
trap cleanup EXIT
if ! ip netns add "$ns_a" 2>/tmp/kestrel_netns_err_$tag; then
  echo "SKIP: cannot create a network namespace here: $(cat /tmp/kestrel_netns_err_$tag)"
  rm -f /tmp/kestrel_netns_err_$tag
  exit 77
fi
rm -f /tmp/kestrel_netns_err_$tag
ip netns add "$ns_b"
ip link add "$va" type veth peer name "$vb"
ip link set "$va" netns "$ns_a"
ip link set "$vb" netns "$ns_b"
ip -n "$ns_a" addr add 10.77.0.1/24 dev "$va"
ip -n "$ns_b" addr add 10.77.0.2/24 dev "$vb"
for ns in "$ns_a" "$ns_b"; do ip -n "$ns" link set lo up; done
ip -n "$ns_a" link set "$va" up
ip -n "$ns_b" link set "$vb" up

status=0
echo "== simple discovery (multicast over the veth link)"
ip -n "$ns_a" route add 224.0.0.0/4 dev "$va"
ip -n "$ns_b" route add 224.0.0.0/4 dev "$vb"
"$bin/kestrel" launch "$here/launch/two_hosts.yaml" --arg ns_pub="$ns_a" --arg ns_sub="$ns_b" || status=1

echo "== clients of a discovery server that is not running: they must not meet"
if "$bin/kestrel" launch "$here/launch/two_hosts.yaml" --arg ns_pub="$ns_a" --arg ns_sub="$ns_b" \
  --arg discovery_server=10.77.0.1:11811 --arg timeout_s=6 >"$logs/no_server.log" 2>&1; then
  echo "FAIL: samples crossed without the discovery server: ROS_DISCOVERY_SERVER was not honoured"
  status=1
elif grep -q "no subscriber matched within 6 s" "$logs/no_server.log" && grep -q "no frame for 6 s" "$logs/no_server.log"; then
  echo "ok: no server, no discovery (the publisher found no subscriber and the subscriber no frame in 6 s)"
else
  echo "FAIL: the launch failed, but not by the two waiting for each other in vain:"
  sed 's/^/     /' "$logs/no_server.log"
  status=1
fi

echo "== discovery server on the drone (10.77.0.1:11811)"
"$bin/kestrel" launch "$here/launch/discovery_server.yaml" --arg ns="$ns_a" --arg address=10.77.0.1 &
server_pid=$!
wait_for 30 "the discovery server to listen on UDP 11811" udp_bound "$ns_a" 11811 || status=1
"$bin/kestrel" launch "$here/launch/two_hosts.yaml" --arg ns_pub="$ns_a" --arg ns_sub="$ns_b" \
  --arg discovery_server=10.77.0.1:11811 || status=1
kill -INT "$server_pid"
wait "$server_pid" 2>/dev/null
server_pid=

echo "== the same component name on two hosts: the second one stops with a clear error"
cfg="$here/config/test_params.yaml"
ip netns exec "$ns_a" "$bin/kestrel-test-params" --config "$cfg" --dds-profile udp >"$logs/first.log" 2>&1 &
first=$!
# Started first, so it is the older of the two: the second must yield to it.
wait_for 30 "the first instance to start" has_line "$logs/first.log" "\] info: started" || status=1
# Its own TMPDIR, so the same-host instance lock cannot be what stops it.
tmp_b=$(mktemp -d)
out=$(ip netns exec "$ns_b" env TMPDIR="$tmp_b" timeout 20 "$bin/kestrel-test-params" --config "$cfg" --dds-profile udp 2>&1)
code=$?
rm -rf "$tmp_b"
kill -INT "$first"
wait "$first"
first=
if [ "$code" = 3 ] && grep -q "another 'test-params' is running on" <<<"$out"; then
  echo "ok: second instance refused (exit 3): $(grep -o "another 'test-params'.*" <<<"$out")"
else
  echo "FAIL: second instance on another host: exit $code, output:"
  echo "$out"
  status=1
fi
exit $status
