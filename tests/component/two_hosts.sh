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
ip netns add "$a"
ip netns add "$b"
ip link add "${tag}a" type veth peer name "${tag}b"
ip link set "${tag}a" netns "$a"
ip link set "${tag}b" netns "$b"
ip -n "$a" addr add 10.231.7.1/24 dev "${tag}a"
ip -n "$b" addr add 10.231.7.2/24 dev "${tag}b"
for ns in "$a" "$b"; do
  ip -n "$ns" link set lo up
done
ip -n "$a" link set "${tag}a" up
ip -n "$b" link set "${tag}b" up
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
