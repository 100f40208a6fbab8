#!/usr/bin/env bash
# perf: the chain's reaction over DDS, the five processes as `taut run` launches them. The
# reaction is a sonar ping's stamp to the first ActuatorCommand derived from it (wall time,
# from the run's recording: summary.json "reaction_s"). Budgets (issue 14), on this 2-core VM:
#   warp 1, Fig. 6(a), 60 s of the mission, five runs: p50 <= 3 ms, p99 <= 5 ms each, and the
#   p50s within 2 ms of each other (no start-up phase decides the latency);
#   warp 4, the whole mission: p99 <= 10 ms.
# And issue 15's: the whole system (the five components and `taut run`, recorder included)
# at warp 1 uses <= 10 % of one core while flying (summary.json "cpu_percent_total"), each run.
# Prints every run's figures and each budget's verdict; exits 1 if one is missed.
#   reaction.sh BIN_DIR SOURCE_DIR [RUNS]
set -euo pipefail
bin=$1
src=$2
runs=${3:-5}
out=$(mktemp -d /tmp/taut-reaction.XXXXXX)
trap 'rm -rf "$out"' EXIT
mission="$src/deploy/missions/fig6a.yaml"
domain=$((60 + $$ % 100))

# reaction_s's "p50", "p99", "max" or "count" from a summary.json (seconds; count as is).
field() {
  local v
  v=$(grep -o '"reaction_s":{[^}]*}' "$1" | grep -o "\"$2\":[-0-9.e+]*" | cut -d: -f2) || true
  if [ -z "$v" ]; then echo "reaction.sh: no reaction_s.$2 in $1" >&2; exit 1; fi
  echo "$v"
}
ms() { awk -v x="$1" 'BEGIN { printf "%.2f", x * 1000 }'; }

fail=0
verdict() {  # verdict NAME MET(0|1) DETAIL
  if [ "$2" = 1 ]; then echo "budget $1: met ($3)"; else echo "budget $1: NOT MET ($3)"; fail=1; fi
}

echo "reaction latency, ping to the first actuator command (wall ms)"
printf '%-10s %8s %8s %8s %8s %8s\n' run pings p50 p99 max "CPU %"
p50s=()
cpus=()
p99_ok=1
for i in $(seq 1 "$runs"); do
  d="$out/w1-$i"
  # --timeout is sim time: at warp 1, 60 s of the mission after the goal.
  rc=0
  "$bin/taut" run "$mission" --warp 1 --timeout 60 --no-plots --domain "$domain" --out "$d" \
    >"$out/w1-$i.log" 2>&1 || rc=$?
  if [ "$rc" != 0 ] && [ "$rc" != 4 ]; then  # 4: the timeout this benchmark asked for
    echo "run $i failed (exit $rc):"; tail -20 "$out/w1-$i.log"; exit 1
  fi
  s="$d/summary.json"
  p50=$(field "$s" p50); p99=$(field "$s" p99)
  cpu=$(grep -o '"cpu_percent_total":[-0-9.e+]*' "$s" | cut -d: -f2)
  printf '%-10s %8s %8s %8s %8s %8.1f\n' "warp1-$i" "$(field "$s" count)" "$(ms "$p50")" "$(ms "$p99")" \
    "$(ms "$(field "$s" max)")" "$cpu"
  cpus+=("$cpu")
  p50s+=("$p50")
  awk -v x="$p99" 'BEGIN { exit !(x <= 0.005) }' || p99_ok=0
done
spread=$(printf '%s\n' "${p50s[@]}" | sort -g | awk 'NR==1{lo=$1} {hi=$1} END {print hi-lo}')
p50_ok=1
for p in "${p50s[@]}"; do awk -v x="$p" 'BEGIN { exit !(x <= 0.003) }' || p50_ok=0; done
verdict "warp 1 p50 <= 3 ms" "$p50_ok" "$(for p in "${p50s[@]}"; do printf '%s ' "$(ms "$p")"; done)ms"
verdict "warp 1 p99 <= 5 ms" "$p99_ok" "every run above"
cpu_ok=1
for c in "${cpus[@]}"; do awk -v x="$c" 'BEGIN { exit !(x <= 10) }' || cpu_ok=0; done
verdict "warp 1 whole system CPU <= 10 % of one core" "$cpu_ok" "$(printf '%.1f ' "${cpus[@]}")%"
verdict "p50 spread over $runs runs <= 2 ms" "$(awk -v x="$spread" 'BEGIN { print (x <= 0.002) }')" "$(ms "$spread") ms"

d="$out/w4"
"$bin/taut" run "$mission" --warp 4 --no-plots --domain "$domain" --out "$d" >"$out/w4.log" 2>&1 ||
  { echo "warp 4 run failed:"; tail -20 "$out/w4.log"; exit 1; }
p99=$(field "$d/summary.json" p99)
printf '%-10s %8s %8s %8s %8s\n' warp4 "$(field "$d/summary.json" count)" \
  "$(ms "$(field "$d/summary.json" p50)")" "$(ms "$p99")" "$(ms "$(field "$d/summary.json" max)")"
verdict "warp 4 p99 <= 10 ms" "$(awk -v x="$p99" 'BEGIN { print (x <= 0.010) }')" "$(ms "$p99") ms"
exit "$fail"
