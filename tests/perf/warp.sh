#!/usr/bin/env bash
# perf: the highest warp at which Fig. 6(a) holds its contract on this machine: the goal
# reached, no data sample missing from the recording, the deadline misses within the budget
# (50 per 10,000 samples; tools/taut/run_analysis.hpp, Budget). Flies the whole mission at each
# warp in turn, prints each verdict and the highest warp at which it and every lower one
# passed. Issue 15's budget: warp 10 holds. Exits 1 if it does not.
#   warp.sh BIN_DIR SOURCE_DIR [WARPS...]
set -euo pipefail
bin=$1
src=$2
shift 2
warps=("$@")
[ ${#warps[@]} -gt 0 ] || warps=(4 8 10 12 15)
out=$(mktemp -d /tmp/taut-warp.XXXXXX)
trap 'rm -rf "$out"' EXIT
domain=$((60 + $$ % 100))
num() { grep -o "\"$2\":[-0-9.e+]*" "$1" | head -1 | cut -d: -f2; }

printf '%-6s %-14s %9s %10s %8s %8s  %s\n' warp outcome travel_s "misses/10k" missing "CPU %" verdict
highest=0
holding=1
for w in "${warps[@]}"; do
  d="$out/w$w"
  rc=0
  /usr/bin/time -f '%e %U %S' -o "$out/time-$w" "$bin/taut" run "$src/deploy/missions/fig6a.yaml" \
    --warp "$w" --no-plots --domain "$domain" --out "$d" >"$out/w$w.log" 2>&1 || rc=$?
  if [ ! -f "$d/summary.json" ]; then
    echo "warp $w: no summary (exit $rc)"; tail -5 "$out/w$w.log"; holding=0; continue
  fi
  s="$d/summary.json"
  pass=$(grep -o '"pass":[a-z]*' "$s" | cut -d: -f2)
  # CPU of the taut run process alone (recorder, monitor); the components report theirs in Health.
  read -r wall user sys <"$out/time-$w"
  cpu=$(awk -v u="$user" -v s="$sys" -v w="$wall" 'BEGIN { printf "%.1f", 100 * (u + s) / w }')
  printf '%-6s %-14s %9.1f %10.1f %8s %8s  %s\n' "$w" "$(grep -o '"outcome":"[^"]*"' "$s" | cut -d'"' -f4)" \
    "$(num "$s" travel_time_s)" "$(num "$s" misses_per_10k)" "$(num "$s" samples_lost)" "$cpu" \
    "$(grep -o '"failures":\[[^]]*\]' "$s" | cut -d: -f2)"
  if [ "$pass" = true ] && [ "$holding" = 1 ]; then highest=$w; else holding=0; fi
done
echo "highest warp holding the contract (and every lower one tried): $highest"
awk -v h="$highest" 'BEGIN { exit !(h >= 10) }' && echo "budget warp 10 holds: met" || { echo "budget warp 10 holds: NOT MET"; exit 1; }
