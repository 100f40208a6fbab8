#!/usr/bin/env bash
# Component tier: the monitoring tools observe a component on another "machine". Two network
# namespaces joined by a veth pair (addresses only inside them) stand for two hosts; both
# sides use the taut.participant.lan profile. Needs root and iproute2 (CI has both).
set -euo pipefail
bin="$1"
tag="t$$"
a="taut_${tag}_a"; b="taut_${tag}_b"
domain=$(( 40 + $$ % 190 ))
cleanup() {
  [ -n "${pid:-}" ] && kill -INT "$pid" 2>/dev/null && wait "$pid" 2>/dev/null || true
  ip netns del "$a" 2>/dev/null || true
  ip netns del "$b" 2>/dev/null || true
}
trap cleanup EXIT
. "$(dirname "${BASH_SOURCE[0]}")/../support/netns.sh"
two_hosts_netns "$a" "$b" "$tag" 10.231.7.1 10.231.7.2
ip -n "$a" route add 224.0.0.0/4 dev "${tag}a"
ip -n "$b" route add 224.0.0.0/4 dev "${tag}b"

opts=(--participant-profile taut.participant.lan --domain "$domain")
ip netns exec "$a" "$bin/taut-vehicle" "${opts[@]}" >/dev/null 2>&1 &
pid=$!

out=$(ip netns exec "$b" "$bin/taut" topic list "${opts[@]}" --expect taut/health --wait 20)
echo "$out"
echo "$out" | grep -Eq '^taut/health +taut::msg::Health +1 +0$'
out=$(ip netns exec "$b" "$bin/taut" health "${opts[@]}" --expect taut-vehicle --wait 20)
echo "$out"
echo "$out" | grep -Eq '^taut-vehicle .* ACTIVE '
out=$(ip netns exec "$b" "$bin/taut" topic hz taut/health "${opts[@]}" --count 2 --timeout 20)
echo "$out"
echo "$out" | grep -Eq '^average rate: (0\.9[5-9]|1\.0[0-5])'
echo "two hosts: ok"
