#!/usr/bin/env bash
# System tier: the Debian package (tools/package builds the same with cpack).
#   tests/install/package.sh BUILD_DIR
# Builds the .deb from BUILD_DIR, checks its Depends (from the binaries' shared libraries) and
# its file list, unpacks it into a scratch root and runs every binary's --help from there, and
# verifies the systemd unit with systemd-analyze (against the scratch root) where it exists.
set -euo pipefail
build=$1
work=$(mktemp -d /tmp/taut-package.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "package.sh: FAIL: $*" >&2; exit 1; }

(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/out") >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; fail "cpack"; }
deb=$(ls "$work"/out/taut_*.deb)
depends=$(dpkg-deb -f "$deb" Depends)
echo "package.sh: $(basename "$deb"), $(du -h "$deb" | cut -f1); Depends: $depends"
for d in libfastrtps2.9 libfastcdr1 libyaml-cpp0.7 libsqlite3-0 libcairo2 fastdds-tools; do
  grep -q "$d" <<<"$depends" || fail "Depends lacks $d"
done
dpkg-deb -c "$deb" | awk '{print $6}' >"$work/files"
for f in ./usr/bin/taut ./usr/bin/taut-planner ./usr/share/taut/qos/taut_qos.xml \
  ./usr/share/taut/missions/fig6a.yaml ./usr/include/taut/msg/health.h \
  ./usr/lib/systemd/system/taut@.service; do
  grep -qx "$f" "$work/files" || fail "not in the package: $f"
done
grep -q "/cmake/taut/tautConfig.cmake$" "$work/files" || fail "no tautConfig.cmake in the package"

dpkg-deb -x "$deb" "$work/root"
for b in taut taut-vehicle taut-sonar taut-modeller taut-planner taut-autopilot; do
  "$work/root/usr/bin/$b" --help >"$work/help" 2>&1 || fail "$b --help: $(cat "$work/help")"
done
grep -q "ExecStart=/usr/bin/taut launch" "$work/root/usr/lib/systemd/system/taut@.service" ||
  fail "the unit does not run /usr/bin/taut"
if command -v systemd-analyze >/dev/null; then
  cp "$work/root/usr/lib/systemd/system/taut@.service" "$work/taut@local.service"
  sed -i "s|/usr/bin/taut|$work/root/usr/bin/taut|" "$work/taut@local.service"
  systemd-analyze verify "$work/taut@local.service" >"$work/verify" 2>&1 ||
    { cat "$work/verify"; fail "systemd-analyze verify"; }
  if [ -s "$work/verify" ]; then cat "$work/verify"; fail "systemd-analyze verify warned"; fi
  echo "package.sh: systemd-analyze verify: clean"
else
  echo "package.sh: systemd-analyze not here: unit not verified"
fi
