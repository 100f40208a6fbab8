#!/usr/bin/env bash
# perf: what DDS Security costs. Fig. 6(a) at warp 1 for 60 s of the mission, flown plain and
# with `--security` (every process authenticated, discovery and liveliness encrypted, data
# encrypted with AES-GCM; the shipped governance), RUNS pairs alternating on one machine, so both
# see the same host. Prints each run's reaction (a sonar ping to the first ActuatorCommand
# derived from it, wall ms, summary.json "reaction_s") and CPU per process (% of one core while
# flying), then the medians side by side and their ratio.
# Budget (issue 20): the median over the runs of the secure reaction p99 within 1 ms of the
# plain one's. Exits 1 if it is missed.
#   security.sh BIN_DIR SOURCE_DIR [RUNS]
set -euo pipefail
bin=$1
src=$2
runs=${3:-3}
out=$(mktemp -d /tmp/taut-security-bench.XXXXXX)
trap 'rm -rf "$out"' EXIT
mission="$src/deploy/missions/fig6a.yaml"
domain=$((60 + $$ % 100))
"$bin/taut" security init "$out/material" --days 1 >/dev/null

# reaction_s's "p50", "p99" or "count" from a summary.json.
field() {
  local v
  v=$(grep -o '"reaction_s":{[^}]*}' "$1" | grep -o "\"$2\":[-0-9.e+]*" | cut -d: -f2) || true
  if [ -z "$v" ]; then echo "security.sh: no reaction_s.$2 in $1" >&2; exit 1; fi
  echo "$v"
}
# One process's CPU percentage from a summary.json's "cpu_percent" object.
cpu_of() {
  grep -o '"cpu_percent":{[^}]*}' "$1" | grep -o "\"$2\":[-0-9.e+]*" | cut -d: -f2
}
ms() { awk -v x="$1" 'BEGIN { printf "%.2f", x * 1000 }'; }
median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }

procs=(taut-vehicle taut-sonar taut-modeller taut-planner taut-autopilot "taut run")
printf '%-10s %6s %8s %8s' run pings "p50 ms" "p99 ms"
for p in "${procs[@]}"; do printf ' %9s' "${p#taut-}"; done
printf ' %7s\n' "all %"
for i in $(seq 1 "$runs"); do
  for mode in plain secure; do
    d="$out/$mode-$i"
    extra=()
    [ "$mode" = secure ] && extra=(--security "$out/material")
    rc=0
    "$bin/taut" run "$mission" --warp 1 --timeout 60 --no-plots --domain "$domain" --out "$d" \
      "${extra[@]}" >"$d.log" 2>&1 || rc=$?
    if [ "$rc" != 0 ] && [ "$rc" != 4 ]; then  # 4: the timeout this benchmark asked for
      echo "$mode run $i failed (exit $rc):"; tail -20 "$d.log"; exit 1
    fi
    s="$d/summary.json"
    printf '%-10s %6s %8s %8s' "$mode-$i" "$(field "$s" count)" "$(ms "$(field "$s" p50)")" \
      "$(ms "$(field "$s" p99)")"
    for p in "${procs[@]}"; do printf ' %9.1f' "$(cpu_of "$s" "$p")"; done
    printf ' %7.1f\n' "$(grep -o '"cpu_percent_total":[-0-9.e+]*' "$s" | cut -d: -f2)"
    field "$s" p50 >>"$out/$mode.p50"
    field "$s" p99 >>"$out/$mode.p99"
    grep -o '"cpu_percent_total":[-0-9.e+]*' "$s" | cut -d: -f2 >>"$out/$mode.cpu"
  done
done
for mode in plain secure; do
  eval "${mode}_p50=$(median <"$out/$mode.p50") ${mode}_p99=$(median <"$out/$mode.p99") ${mode}_cpu=$(median <"$out/$mode.cpu")"
done
echo "medians over $runs runs each:"
printf '  reaction p50: plain %s ms, secure %s ms (ratio %.2f)\n' "$(ms "$plain_p50")" \
  "$(ms "$secure_p50")" "$(awk -v a="$secure_p50" -v b="$plain_p50" 'BEGIN { print a / b }')"
printf '  reaction p99: plain %s ms, secure %s ms (ratio %.2f)\n' "$(ms "$plain_p99")" \
  "$(ms "$secure_p99")" "$(awk -v a="$secure_p99" -v b="$plain_p99" 'BEGIN { print a / b }')"
printf '  whole-system CPU: plain %.1f %%, secure %.1f %% of one core (ratio %.2f)\n' "$plain_cpu" \
  "$secure_cpu" "$(awk -v a="$secure_cpu" -v b="$plain_cpu" 'BEGIN { print a / b }')"
if awk -v a="$secure_p99" -v b="$plain_p99" 'BEGIN { exit !(a - b <= 0.001) }'; then
  echo "budget secure reaction p99 within 1 ms of plain: met ($(ms "$secure_p99") vs $(ms "$plain_p99") ms)"
else
  echo "budget secure reaction p99 within 1 ms of plain: NOT MET ($(ms "$secure_p99") vs $(ms "$plain_p99") ms)"
  exit 1
fi
