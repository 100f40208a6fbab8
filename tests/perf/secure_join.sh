#!/usr/bin/env bash
# Perf tier (issue 35 item 6): how long a monitor joining a running secure system waits for
# what it came for. A secure system runs on one "host" (a network namespace) or split over two
# (a veth pair, UDP only, simple discovery as in two_hosts_mission.sh --security); then a new
# `taut health --expect <all five> --security` is started JOINS times, one after another,
# alternating between the hosts, and each one's wall time from start to having seen every
# component's Health is taken. Reports p50, p99 and max per layout, and (beside, as a
# diagnostic) how many joins met a stalled handshake and joined again as a new participant. Budget: p99 under 5 s in
# each layout, no join failed (a join that sees nothing within 60 s counts as 60 s and fails).
# Needs root and iproute2.
#   secure_join.sh BIN_DIR SOURCE_DIR [--joins N] [--layout one|two|both] [--plain]
# --plain: the same without DDS Security, to tell what security adds.
set -euo pipefail
bin="$1"
src=$(cd "$2" && pwd)
shift 2
joins=20
layouts="one two"
plain=0
while [ $# -gt 0 ]; do
  case "$1" in
    --joins) joins="$2"; shift ;;
    --layout) case "$2" in both) layouts="one two" ;; *) layouts="$2" ;; esac; shift ;;
    --plain) plain=1 ;;
    *) echo "secure_join.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
tag="j$$"
a="taut_${tag}_a"; b="taut_${tag}_b"
ipa=10.231.9.1; ipb=10.231.9.2
domain=$(( 40 + ($$ * 7) % 190 ))
work=$(mktemp -d /tmp/taut-secure-join.XXXXXX)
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
if [ "$plain" = 0 ]; then
  security="$work/security"
  "$bin/taut" security init "$security" --days 1 > /dev/null
fi
cfg="$src/deploy/config"
comp() { echo "      - {name: $1, program: taut-$1, config: $cfg/$1.yaml, args: \"\", restart: on-failure, nice: 0, rt_priority: 0}"; }
system() {  # system LAYOUT: the system file's text
  cat <<YAML
name: secure-join
domain: $domain
qos_file: "$src/deploy/qos/taut_qos.xml"
warp: 1
participant_profile: taut.participant.lan.udp
security: "$security"
discovery: {mode: simple, server_machine: "", server_address: 127.0.0.1, server_port: 11811}
restart: {backoff_initial_s: 0.5, backoff_max_s: 4, stable_after_s: 30, max_restarts: 5}
machines:
  - name: a
    components:
$(comp vehicle)
$(comp sonar)
YAML
  if [ "$1" = two ]; then echo "  - name: b"; echo "    components:"; fi
  comp modeller; comp planner; comp autopilot
}
export TAUT_QOS_FILE="$src/deploy/qos/taut_qos.xml"
export TAUT_SECURITY_DIR="$security"
tool=(--participant-profile taut.participant.lan.udp --domain "$domain")
all=taut-vehicle,taut-sonar,taut-modeller,taut-planner,taut-autopilot
# Diagnostic only: the namespace's UDP datagrams dropped for a full receive buffer so far.
udp_drops() { ip netns exec "$1" awk '/^Udp:/ { if (n++) print $6 }' /proc/net/snmp; }
failed=0
for layout in $layouts; do
  system "$layout" > "$work/$layout.yaml"
  machines=a; hosts=("$a"); [ "$layout" = two ] && { machines="a b"; hosts=("$a" "$b"); }
  for m in $machines; do
    ns=$a; [ "$m" = b ] && ns=$b
    ip netns exec "$ns" "$bin/taut" launch "$work/$layout.yaml" --machine "$m" --quiet \
      --log-dir "$work/$layout-$m" > "$work/$layout-$m.out" 2>&1 &
    pids+=($!)
  done
  # The system is up when a first monitor sees all five (not counted).
  ip netns exec "$a" "$bin/taut" health "${tool[@]}" --expect "$all" --wait 90 > /dev/null 2>&1 \
    || { echo "the $layout-host system did not come up"; cat "$work"/"$layout"-*.out; exit 1; }
  times=()
  rejoined=0
  for i in $(seq 1 "$joins"); do
    ns=${hosts[$(( i % ${#hosts[@]} ))]}
    drops0=$(udp_drops "$ns")
    t0=$(date +%s%N)
    ok=1
    ip netns exec "$ns" "$bin/taut" health "${tool[@]}" --expect "$all" --wait 60 > "$work/join.out" 2>&1 || ok=0
    t=$(( ($(date +%s%N) - t0) / 1000000 ))
    times+=("$t")
    grep -q "joining again as a new participant" "$work/join.out" && rejoined=$(( rejoined + 1 ))
    if [ "$ok" = 0 ]; then
      failed=$(( failed + 1 ))
      missing=$(for c in ${all//,/ }; do grep -q "^$c " "$work/join.out" || echo -n "$c "; done)
      echo "  join $i from ${ns##*_} FAILED after $t ms: no Health from ${missing:-?}; UDP receive-buffer drops in that host meanwhile: $(( $(udp_drops "$ns") - drops0 ))"
      grep -E '^  taut-[a-z]+: no Health' "$work/join.out" || true
    fi
  done
  sorted=$(printf '%s\n' "${times[@]}" | sort -n)
  n=${#times[@]}
  pick() { echo "$sorted" | sed -n "$1p"; }  # the 1-based rank's value
  p50=$(pick $(( (n + 1) / 2 )))
  p99=$(pick $(( (99 * n + 99) / 100 )))
  max=$(pick "$n")
  echo "$layout host(s): $n joins, time to every component's Health [ms]: p50 $p50 p99 $p99 max $max"
  echo "  all: $(echo $sorted)"
  echo "  joins that met a stalled handshake and joined again (diagnostic): $rejoined"
  [ "$p99" -lt 5000 ] || { echo "  over budget: p99 $p99 ms >= 5000 ms"; failed=$(( failed + 1 )); }
  stop_pids
done
[ "$failed" = 0 ] && echo "PASS" || { echo "FAIL"; exit 1; }
