#!/usr/bin/env bash
# System tier: the Debian packages (tools/package builds the same with cpack).
#   tests/install/package.sh BUILD_DIR
# Builds the packages from BUILD_DIR and checks them: taut's Depends (from the binaries' shared
# libraries) and file list, its postinst/postrm, stripped binaries whose debug files are in
# taut-dbgsym by build id, taut-dev's headers, libraries and CMake package (and none of them in
# taut); unpacks taut into a scratch root and runs every binary's --help from there; verifies
# the systemd unit with systemd-analyze; and runs lintian, which may report only the tags
# docs/install.md explains.
set -euo pipefail
build=$1
work=$(mktemp -d /tmp/taut-package.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "package.sh: FAIL: $*" >&2; exit 1; }

(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/out") >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; fail "cpack"; }
deb=$(ls "$work"/out/taut_*.deb)
dev=$(ls "$work"/out/taut-dev_*.deb)
dbg=$(ls "$work"/out/taut-dbgsym_*.ddeb)
depends=$(dpkg-deb -f "$deb" Depends)
echo "package.sh: $(basename "$deb"), $(du -h "$deb" | cut -f1); Depends: $depends"
for d in libfastrtps2.9 libfastcdr1 libyaml-cpp0.7 libsqlite3-0 libcairo2 fastdds-tools; do
  grep -q "$d" <<<"$depends" || fail "Depends lacks $d"
done
version=$(dpkg-deb -f "$deb" Version)
dev_depends=$(dpkg-deb -f "$dev" Depends)
echo "package.sh: $(basename "$dev"), $(du -h "$dev" | cut -f1); Depends: $dev_depends"
grep -q "taut (= $version)" <<<"$dev_depends" || fail "taut-dev does not depend on taut (= $version)"
for d in libfastrtps-dev libyaml-cpp-dev libboost-dev; do
  grep -q "$d" <<<"$dev_depends" || fail "taut-dev's Depends lacks $d"
done

dpkg-deb -c "$deb" | awk '{print $6}' >"$work/files"
dpkg-deb -c "$dev" | awk '{print $6}' >"$work/dev-files"
for f in ./usr/bin/taut ./usr/bin/taut-planner ./usr/share/taut/qos/taut_qos.xml \
  ./usr/share/taut/missions/fig6a.yaml ./usr/lib/systemd/system/taut@.service \
  ./usr/share/doc/taut/copyright ./usr/share/doc/taut/changelog.gz; do
  grep -qx "$f" "$work/files" || fail "not in taut: $f"
done
if grep -E '^\./usr/(include|lib/.*\.a$|lib/.*/cmake)' "$work/files"; then
  fail "development files in taut (they belong in taut-dev)"
fi
if grep -q '^\./usr/share/taut/debian' "$work/files"; then fail "the packaging files in share/taut"; fi
grep -qx ./usr/include/taut/msg/health.h "$work/dev-files" || fail "no health.h in taut-dev"
grep -q "/cmake/taut/tautConfig.cmake$" "$work/dev-files" || fail "no tautConfig.cmake in taut-dev"
grep -q "/libtaut_planning.a$" "$work/dev-files" || fail "no libtaut_planning.a in taut-dev"

# The maintainer scripts reload systemd, and only where systemd runs.
dpkg-deb -e "$deb" "$work/control"
for s in postinst postrm; do
  [ -x "$work/control/$s" ] || fail "taut has no executable $s"
  grep -q 'systemctl --system daemon-reload' "$work/control/$s" || fail "$s does not reload systemd"
  grep -q '/run/systemd/system' "$work/control/$s" || fail "$s does not check that systemd runs"
  sh -n "$work/control/$s" || fail "$s is not valid sh"
done

dpkg-deb -x "$deb" "$work/root"
dpkg-deb -x "$dbg" "$work/dbg"
for b in taut taut-vehicle taut-sonar taut-modeller taut-planner taut-autopilot; do
  "$work/root/usr/bin/$b" --help >"$work/help" 2>&1 || fail "$b --help: $(cat "$work/help")"
  # Stripped: no symbol table left; the debug file is in taut-dbgsym under its build id.
  if readelf -S "$work/root/usr/bin/$b" | grep -q '\.symtab'; then fail "$b is not stripped"; fi
  id=$(readelf -n "$work/root/usr/bin/$b" | awk '/Build ID:/ {print $3}')
  [ -n "$id" ] || fail "$b has no build id"
  [ -f "$work/dbg/usr/lib/debug/.build-id/${id:0:2}/${id:2}.debug" ] ||
    fail "taut-dbgsym has no debug file for $b (build id $id)"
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

# lintian: every tag it reports must be one docs/install.md explains ("What lintian says").
explained='^(no-manual-page)$'
if command -v lintian >/dev/null; then
  lintian --tag-display-limit 0 "$deb" "$dev" >"$work/lintian" 2>&1 || true
  cat "$work/lintian"
  grep -E '^[EW]: ' "$work/lintian" | awk '{print $3}' | sort -u >"$work/tags" || true
  unexplained=$(grep -Ev "$explained" "$work/tags" || true)
  [ -z "$unexplained" ] || fail "lintian tags docs/install.md does not explain: $(echo $unexplained)"
  echo "package.sh: lintian: $(wc -l <"$work/tags") tags, every one explained"
else
  echo "package.sh: lintian not here: not run"
fi
