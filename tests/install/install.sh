#!/usr/bin/env bash
# System tier: an installed Taut works on its own.
#   tests/install/install.sh BUILD_DIR SOURCE_DIR
# 1. `cmake --install` into a scratch prefix, then moved elsewhere: no path to the checkout,
#    the build tree or the first prefix is left to lean on.
# 2. The installed `taut run` flies Fig. 6(a) from a directory with no deploy/, on the
#    installed share/taut alone, and reaches the goal with clearance.
# 3. A downstream CMake project finds the package (find_package(taut)), links taut::msgs and
#    taut::geometry, and publishes VehicleState with Taut's QoS profile; the installed
#    `taut topic echo` reads it back.
# 4. docs/install.md's service recipe as written: a shipped system file copied to
#    etc/taut/system.yaml (its domain edited) starts all five components with `taut launch`.
set -euo pipefail
build=$1
src=$2
work=$(mktemp -d /tmp/taut-install.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "install.sh: FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/first" >"$work/install.log"
mv "$work/first" "$work/prefix"
prefix=$work/prefix
for f in bin/taut bin/taut-vehicle bin/taut-sonar bin/taut-modeller bin/taut-planner \
  bin/taut-autopilot include/taut/msg/vehicle_state.h include/taut/idl/vehicle_state.idl \
  include/taut/common/geometry/geometry.hpp share/taut/qos/taut_qos.xml \
  share/taut/missions/fig6a.yaml share/taut/scenarios/fig6a.yaml share/taut/config/planner.yaml \
  share/taut/systems/local.yaml lib/systemd/system/taut@.service; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
ls "$prefix"/lib*/cmake/taut/tautConfig.cmake >/dev/null || fail "no tautConfig.cmake"
if strings "$prefix/bin/taut" "$prefix/bin/taut-sonar" | grep -q "$src/deploy"; then
  fail "a binary names the checkout's deploy/"
fi
grep -q "ExecStart=$work/first/bin/taut launch" "$prefix/lib/systemd/system/taut@.service" ||
  fail "the unit does not run the installed taut: $(grep ExecStart "$prefix"/lib/systemd/system/taut@.service)"

# 2. From a directory without deploy/: the mission, its scenario and the QoS file come from
#    the installed share/taut.
mkdir "$work/elsewhere"
cd "$work/elsewhere"
"$prefix/bin/taut" run deploy/missions/fig6a.yaml --warp 8 --domain 86 --out "$work/run" \
  --no-plots >"$work/run.log" 2>&1 || { cat "$work/run.log"; fail "installed taut run failed"; }
summary=$(cat "$work/run/summary.json")
echo "$summary" | grep -q '"outcome":"goal_reached"' || { cat "$work/run.log"; fail "no goal: $summary"; }
echo "$summary" | grep -q '"clearance_ok":true' || fail "clearance: $summary"
echo "install.sh: installed taut run: $(grep -o '"travel_time_s":[0-9.]*' <<<"$summary")"

# 3. Downstream.
cmake -S "$src/tests/install/downstream" -B "$work/downstream" -DCMAKE_PREFIX_PATH="$prefix" \
  >"$work/downstream.log" 2>&1 || { cat "$work/downstream.log"; fail "find_package(taut)"; }
cmake --build "$work/downstream" >>"$work/downstream.log" 2>&1 ||
  { cat "$work/downstream.log"; fail "downstream build"; }
"$work/downstream/publish_state" 87 20 &
publisher=$!
echo_out=$("$prefix/bin/taut" topic echo taut/vehicle_state --json --count 1 --timeout 15 \
  --domain 87) || { kill $publisher; fail "taut topic echo read nothing: $echo_out"; }
kill $publisher 2>/dev/null || true
wait $publisher 2>/dev/null || true
echo "$echo_out" | grep -Eq '"x_m":50(\.0*)?[,}]' || fail "unexpected sample: $echo_out"
echo "install.sh: downstream VehicleState read back: ok"

# 4. The service recipe: cp share/taut/systems/local.yaml /etc/taut/system.yaml, then the
#    unit's command line (taut launch $TAUT_SYSTEM --machine local).
mkdir -p "$work/etc/taut"
cp "$prefix/share/taut/systems/local.yaml" "$work/etc/taut/system.yaml"
sed -i 's/^domain: 0$/domain: 88/' "$work/etc/taut/system.yaml"
grep -q '^domain: 88$' "$work/etc/taut/system.yaml" || fail "could not set the domain"
cd /
"$prefix/bin/taut" launch "$work/etc/taut/system.yaml" --machine local --quiet --for 60 \
  >"$work/launch.log" 2>&1 &
launcher=$!
health=$("$prefix/bin/taut" health --domain 88 --wait 40 \
  --expect taut-vehicle,taut-sonar,taut-modeller,taut-planner,taut-autopilot 2>&1) || {
  kill -TERM $launcher 2>/dev/null || true
  wait $launcher 2>/dev/null || true
  cat "$work/launch.log"
  fail "the copied system file did not start all five components: $health"
}
kill -TERM $launcher
wait $launcher || { cat "$work/launch.log"; fail "taut launch did not stop cleanly"; }
echo "install.sh: the service recipe's system file started all five components"
