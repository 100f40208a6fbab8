# Sourced by the two-host tests: two network namespaces joined by a veth pair, with addresses
# only inside them, standing for two hosts. Needs root and iproute2.
#   two_hosts_netns NS_A NS_B IFTAG IP_A IP_B   (IPs without the /24)
two_hosts_netns() {
  local a="$1" b="$2" tag="$3" ipa="$4" ipb="$5"
  ip netns add "$a"
  ip netns add "$b"
  ip link add "${tag}a" type veth peer name "${tag}b"
  ip link set "${tag}a" netns "$a"
  ip link set "${tag}b" netns "$b"
  ip -n "$a" addr add "$ipa/24" dev "${tag}a"
  ip -n "$b" addr add "$ipb/24" dev "${tag}b"
  ip -n "$a" link set lo up
  ip -n "$b" link set lo up
  ip -n "$a" link set "${tag}a" up
  ip -n "$b" link set "${tag}b" up
}

# Stops the processes of the caller's `pids` array (SIGINT, then waits for each) and empties it.
stop_pids() {
  local p
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  pids=()
}
