#!/usr/bin/env bash
# System tier: one system on two "machines". Two network namespaces joined by a veth pair
# (addresses only inside them) stand for two hosts. `taut launch` on host A runs the vehicle
# simulator, the sonar emulator and the Fast DDS discovery server; on host B the modeller,
# the planner and the autopilot. Every process uses UDP only (taut.participant.lan.udp) and
# finds the others through the discovery server. A goal sent from B is reached; the
# monitoring tools work from either side; no process creates shared-memory files.
# Needs root and iproute2 (CI has both).
#   two_hosts_mission.sh BIN_DIR SOURCE_DIR [--security]
# With --security, `taut security init` makes the material and every process (components,
# launchers' readiness readers, tools, the goal) joins with its own identity. Fast DDS 2.9's
# discovery server cannot serve secure participants (DDS Security rewrites the server's GUID
# prefix, which its clients derive from ROS_DISCOVERY_SERVER; secure discovery servers came in
# Fast DDS 2.10), so the secure system uses simple discovery (multicast SPDP on the link).
set -euo pipefail
bin="$1"
src="$2"
secure=0
[ "${3:-}" = "--security" ] && secure=1
tag="m$$"
a="taut_${tag}_a"; b="taut_${tag}_b"
ipa=10.231.8.1; ipb=10.231.8.2
domain=$(( 40 + ($$ * 3) % 190 ))
work=$(mktemp -d /tmp/taut-two-hosts.XXXXXX)
pids=()
cleanup() {
  stop_pids
  ip netns del "$a" 2>/dev/null || true
  ip netns del "$b" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
. "$(dirname "${BASH_SOURCE[0]}")/../support/netns.sh"
two_hosts_netns "$a" "$b" "$tag" $ipa $ipb

security=""
discovery="{mode: server, server_machine: a, server_address: $ipa, server_port: 11811}"
if [ "$secure" = 1 ]; then
  security="$work/security"
  "$bin/taut" security init "$security" --days 1 > /dev/null
  discovery="{mode: simple, server_machine: \"\", server_address: 127.0.0.1, server_port: 11811}"
fi
cfg="$src/deploy/config"
comp() { echo "      - {name: $1, program: taut-$1, config: $cfg/$1.yaml, args: \"\", restart: on-failure, nice: 0, rt_priority: 0}"; }
cat > "$work/system.yaml" <<YAML
name: two-hosts
domain: $domain
qos_file: "$src/deploy/qos/taut_qos.xml"
warp: 4
participant_profile: taut.participant.lan.udp
security: "$security"
discovery: $discovery
restart: {backoff_initial_s: 0.5, backoff_max_s: 4, stable_after_s: 30, max_restarts: 5}
machines:
  - name: a
    components:
$(comp vehicle)
$(comp sonar)
  - name: b
    components:
$(comp modeller)
$(comp planner)
$(comp autopilot)
YAML
epoch=$(date +%s)
# Shared-memory files that the processes in the two namespaces have mapped or open (other
# tests may run beside this one, so /dev/shm as a whole says nothing about ours).
shm_held() {
  local n=0 p
  for ns in "$a" "$b"; do
    for p in $(ip netns pids "$ns"); do
      n=$(( n + $(grep -c '/dev/shm/' "/proc/$p/maps" 2>/dev/null || true) ))
      n=$(( n + $(ls -l "/proc/$p/fd" 2>/dev/null | grep -c '/dev/shm/' || true) ))
    done
  done
  echo "$n"
}
ip netns exec "$a" "$bin/taut" launch "$work/system.yaml" --machine a --epoch "$epoch" --log-dir "$work/a" > "$work/a.out" 2>&1 &
pids+=($!)
ip netns exec "$b" "$bin/taut" launch "$work/system.yaml" --machine b --epoch "$epoch" --log-dir "$work/b" > "$work/b.out" 2>&1 &
pids+=($!)

export TAUT_QOS_FILE="$src/deploy/qos/taut_qos.xml"
if [ "$secure" = 1 ]; then export TAUT_SECURITY_DIR="$security"; else export ROS_DISCOVERY_SERVER=$ipa:11811; fi
tool=(--participant-profile taut.participant.lan.udp --domain "$domain" --warp 4 --epoch "$epoch")
all=taut-vehicle,taut-sonar,taut-modeller,taut-planner,taut-autopilot
# A fresh participant's view of the system, once: under DDS Security the tools themselves
# join again when Fast DDS 2.9 stalls a handshake (docs/security.md, "Joining";
# tests/perf/secure_join.sh measures it), so a view that fails is the system's.
#   view NS WHAT COMMAND...   (the command's output must match WHAT, an extended regex)
view() {
  local ns="$1" what="$2"; shift 2
  local out
  out=$(ip netns exec "$ns" "$@" 2>&1) && echo "$out" | grep -Eq "$what" && { echo "$out"; return 0; }
  echo "== from $ns failed: $*"; echo "$out" | tail -12
  cat "$work"/*.out; return 1
}
for ns in "$a" "$b"; do
  echo "== taut health from $ns"
  view "$ns" 'taut-autopilot' "$bin/taut" health "${tool[@]}" --expect "$all" --wait 45
done
# The planner runs on B; its paths reach A (and the vehicle's states reach B).
echo "== taut topic hz taut/planned_path from $a"
view "$a" '^average rate: ' "$bin/taut" topic hz taut/planned_path "${tool[@]}" --count 2 --timeout 45
echo "== taut topic hz taut/vehicle_state from $b"
view "$b" '^average rate: ' "$bin/taut" topic hz taut/vehicle_state "${tool[@]}" --count 2 --timeout 45

# The mission: Fig. 6(a)'s obstacles (the sonar's default scenario), goal (300, 0), from B,
# sent once (the sender, a new participant too, stays and joins again itself if a handshake
# stalls).
ip netns exec "$b" "$bin/taut" goal --to 300,0 --clearance 10 --mission two-hosts "${tool[@]}" >> "$work/goal.out" 2>&1 &
pids+=($!)
start=$(date +%s)
reached=no
while [ $(( $(date +%s) - start )) -lt 200 ]; do
  status=$(ip netns exec "$a" "$bin/taut" topic echo taut/planned_path "${tool[@]}" --count 1 --timeout 5 --json 2>/dev/null \
           | grep -o '"status":"[A-Z_]*"' | head -1 || true)
  state=$(ip netns exec "$a" "$bin/taut" topic echo taut/vehicle_state "${tool[@]}" --count 1 --timeout 5 --json 2>/dev/null \
           | grep -o '"truth":{"x_m":[-0-9.e]*,"y_m":[-0-9.e]*' || true)
  echo "  $(( $(date +%s) - start )) s: $state $status"
  if [ "$status" = '"status":"PATH_GOAL_REACHED"' ]; then reached=yes; break; fi
  sleep 3
done
echo "goal reached: $reached"
shm_during=$(shm_held)
echo "shared-memory files held by the processes of the two hosts while flying: $shm_during"
[ "$reached" = yes ] || { cat "$work"/*.out; exit 1; }
[ "$shm_during" = 0 ]
if [ "$secure" = 1 ]; then
  # An outsider on host A (no identity) sees no Taut endpoint while the system flies; the same
  # command with the monitor identity, over the same window, sees them.
  out=$(ip netns exec "$a" "$bin/taut" topic list "${tool[@]}" --wait 3)
  echo "== taut topic list from $a as monitor"; echo "$out"
  echo "$out" | grep -q 'taut/vehicle_state'
  # It finds nothing, says that the domain may be secured, and exits 1.
  if out=$(ip netns exec "$a" env -u TAUT_SECURITY_DIR "$bin/taut" topic list "${tool[@]}" \
    --wait 3 2>&1); then
    echo "== taut topic list from $a without an identity"; echo "$out"
    echo "the outsider's topic list succeeded"; exit 1
  fi
  echo "== taut topic list from $a without an identity"; echo "$out"
  if echo "$out" | grep -q 'taut/'; then echo "an outsider discovered Taut topics"; exit 1; fi
  echo "$out" | grep -q 'is it secured (--security)?' ||
    { echo "the outsider was not told the domain may be secured"; exit 1; }
else
  grep -q 'discovery-server' "$work/a.out"
fi
echo "two hosts mission: ok"
