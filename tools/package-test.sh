#!/usr/bin/env bash
# The package check of issue 7, run by tools/test.sh (so by CI): builds the .deb and .tar.gz
# with CPack from a Release build, validates them (lintian: no errors; desktop-file-validate;
# appstreamcli validate), installs the .deb with apt-get, and runs the INSTALLED programs from an
# empty folder, with the source and build trees hidden from them:
#   mensura-cli synth -> train -> predict, and mensura --screenshot --quit under xvfb-run.
# Also checks that both programs print the version of CMakeLists.txt, and that the installed
# files hold no path into the build or source tree. Removes the package again at the end.
#
#   tools/package-test.sh [build-dir]      default: build/release (configured if missing)
#
# Needs root or sudo (apt-get install). Environment: MENSURA_JOBS (build jobs, default nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
source_dir=$PWD
build=${1:-build/release}
jobs=${MENSURA_JOBS:-$(nproc)}
work=$(mktemp -d /tmp/mensura-package-test.XXXXXX)
failures=()
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
fail() { failures+=("$1"); echo "FAILED: $1"; }

installed_before=$(dpkg-query -W -f='${Status}' mensura 2>/dev/null || true)
cleanup() {
  if [[ $installed_before != *"install ok installed"* ]] &&
     dpkg-query -W -f='${Status}' mensura 2>/dev/null | grep -q 'install ok installed'; then
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get remove -y mensura >/dev/null 2>&1 || true
  fi
  rm -rf "$work"
}
trap cleanup EXIT

version=$(sed -n 's/^project(Mensura VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
[ -n "$version" ] || { echo "no version in CMakeLists.txt"; exit 1; }

echo "== package: configure, build, cpack ($build)"
[ -f "$build/CMakeCache.txt" ] || cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$jobs" --target mensura mensura-cli mensura_packaging_files
rm -f "$build"/mensura_*_amd64.deb "$build"/mensura_*_amd64.tar.gz
(cd "$build" && cpack -G "DEB;TGZ" >"$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; exit 1; }
deb="$build/mensura_${version}_amd64.deb"
tgz="$build/mensura_${version}_amd64.tar.gz"
for f in "$deb" "$tgz"; do [ -f "$f" ] && echo "built $f" || fail "cpack did not write $f"; done
[ -f "$deb" ] || exit 1

echo "== package: contents"
dpkg-deb -f "$deb" Package Version Architecture Depends Maintainer
dpkg-deb -x "$deb" "$work/root"
for f in usr/bin/mensura usr/bin/mensura-cli usr/share/applications/org.mensura.Mensura.desktop \
         usr/share/metainfo/org.mensura.Mensura.metainfo.xml \
         usr/share/icons/hicolor/scalable/apps/org.mensura.Mensura.svg \
         usr/share/icons/hicolor/48x48/apps/org.mensura.Mensura.png \
         usr/share/man/man1/mensura.1.gz usr/share/man/man1/mensura-cli.1.gz \
         usr/share/doc/mensura/copyright; do
  [ -e "$work/root/$f" ] || fail "the package lacks /$f"
done
dpkg-deb -f "$deb" Depends | grep -q 'libqt6' || fail "Depends lacks the Qt6 libraries (SHLIBDEPS)"
# Nothing may reach back into the trees it was built from (RPATH, resource paths).
if grep -rlaF -e "$source_dir/build" -e "$(realpath "$build")" "$work/root" >"$work/paths"; then
  fail "installed files name the build tree: $(tr '\n' ' ' <"$work/paths")"
fi
if readelf -d "$work/root/usr/bin/mensura" "$work/root/usr/bin/mensura-cli" | grep -qE 'RPATH|RUNPATH'; then
  fail "installed binaries carry an RPATH"
fi

echo "== package: validators"
lintian --tag-display-limit 0 "$deb" | tee "$work/lintian.txt" || true
grep -q '^E:' "$work/lintian.txt" && fail "lintian reports errors"
desktop-file-validate "$work/root/usr/share/applications/org.mensura.Mensura.desktop" ||
  fail "desktop-file-validate"
appstreamcli validate --no-net "$work/root/usr/share/metainfo/org.mensura.Mensura.metainfo.xml" ||
  fail "appstreamcli validate"

echo "== package: apt-get install ./$(basename "$deb")"
cp "$deb" "$work/"
(cd "$work" && DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends \
   "./$(basename "$deb")" >"$work/apt.log" 2>&1) || { tail -20 "$work/apt.log"; fail "apt-get install"; exit 1; }

# The installed programs run from an empty folder with an empty home, and with the source and
# build trees out of reach (renamed would disturb other users of the tree; instead HOME, the
# working folder and PATH point away from them, and the check above found no path into them).
run=$work/run
mkdir -p "$run/home"
export HOME=$run/home XDG_CONFIG_HOME=$run/home/.config XDG_CACHE_HOME=$run/home/.cache
export PATH=/usr/bin:/bin
cd "$run"

echo "== package: versions"
cli_version=$(/usr/bin/mensura-cli --version)
gui_version=$(QT_QPA_PLATFORM=offscreen /usr/bin/mensura --version)
echo "$cli_version / $gui_version"
[ "$cli_version" = "mensura-cli $version" ] || fail "mensura-cli --version: $cli_version"
[ "$gui_version" = "mensura $version" ] || fail "mensura --version: $gui_version"

echo "== package: mensura-cli synth -> train -> predict"
if /usr/bin/mensura-cli synth --help >/dev/null 2>&1; then
  /usr/bin/mensura-cli synth --out set --subjects 12 --resolution low >synth.log 2>&1 ||
    { tail synth.log; fail "mensura-cli synth"; }
else
  fail "mensura-cli synth is not available"
fi
if [ -f set/manifest.json ]; then
  /usr/bin/mensura-cli train --set set --out body.mensura-model --quiet || fail "mensura-cli train"
  # Three of the built-in measurement names, with values near the middle of the population.
  printf '{"units": "mm", "values": {"stature": 1700, "chest_circumference": 1000, "waist_circumference": 850}}\n' >targets.json
  /usr/bin/mensura-cli predict --model body.mensura-model --measurements targets.json \
    --out body.ply --report report.json --quiet || fail "mensura-cli predict"
  [ -s body.ply ] && head -c 3 body.ply | grep -q ply || fail "predict wrote no body.ply"
fi

echo "== package: mensura --screenshot under xvfb-run"
if timeout 600 xvfb-run -a -s "-screen 0 1280x800x24" /usr/bin/mensura --screenshot "$run/x.png" \
     --quit >gui.log 2>&1 && file "$run/x.png" | grep -q 'PNG image'; then
  file "$run/x.png"
else
  tail -20 gui.log; fail "mensura --screenshot --quit"
fi

if [ ${#failures[@]} -gt 0 ]; then
  echo "== package: ${#failures[@]} check(s) failed:"; printf '  %s\n' "${failures[@]}"
  exit 1
fi
echo "== package: built, validated, installed and ran"
