#!/usr/bin/env bash
# The package check of issue 7, run by tools/test.sh (so by CI): builds the .deb and .tar.gz
# with CPack from a Release build, validates them (lintian: no errors; desktop-file-validate;
# appstreamcli validate), installs the .deb with apt-get, and runs the INSTALLED programs from an
# empty folder, with the source and build trees hidden from them:
#   mensura-cli synth -> train -> predict (PLY, and glTF and STL read back by assimp), the
#   measurement catalogue, a set in metres refused, every subcommand's --version, the bash
#   completion, the MIME types known to the desktop after installation, and mensura opening a
#   set given as FILE and the built-in population, with --screenshot --quit under xvfb-run.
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
         usr/share/mime/packages/org.mensura.Mensura.xml \
         usr/share/bash-completion/completions/mensura-cli \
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
grep -qx 'Exec=mensura %f' "$work/root/usr/share/applications/org.mensura.Mensura.desktop" ||
  fail "the desktop entry's Exec takes no file"
grep -q 'example\.invalid' "$work/root/usr/share/metainfo/org.mensura.Mensura.metainfo.xml" &&
  fail "the metainfo names a placeholder address"
dpkg-deb -f "$deb" Homepage | grep -q 'example' && fail "the package's Homepage is a placeholder"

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

echo "== package: every subcommand's --version"
for command in $(/usr/bin/mensura-cli --help | sed -n '/^Commands:/,/^$/p' | sed '1d;/^$/d' | awk '{print $1}'); do
  [ "$(/usr/bin/mensura-cli "$command" --version)" = "mensura-cli $version" ] ||
    fail "mensura-cli $command --version"
done

echo "== package: MIME types and bash completion as installed"
printf '{"format": "mensura-design", "version": 1, "targets": {}}\n' >check.mensura-design.json
printf 'MENSMDL\032' >check.mensura-model
for f in check.mensura-design.json check.mensura-model; do
  case $f in
    *.mensura-design.json) want=application/x-mensura-design ;;
    *.mensura-model) want=application/x-mensura-model ;;
  esac
  got=$(XDG_DATA_DIRS=/usr/share gio info -a standard::content-type "$f" 2>/dev/null |
        sed -n 's/.*standard::content-type: //p')
  [ "$got" = "$want" ] && echo "$f: $got" || fail "$f is $got, not $want, after installation"
done
completion=$(bash -c 'source /usr/share/bash-completion/completions/mensura-cli
  COMP_WORDS=(mensura-cli predict --units ""); COMP_CWORD=3; _mensura_cli; echo "${COMPREPLY[*]}"')
[ "$completion" = "mm cm m in" ] || fail "bash completion of predict --units: '$completion'"

echo "== package: mensura-cli measurements"
/usr/bin/mensura-cli measurements >measurements.txt || fail "mensura-cli measurements"
grep -q 'buttock_circumference.*hip girth' measurements.txt || fail "the catalogue lacks the ISO names"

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
  # The same body for other tools, read back by assimp: glTF (metres, Y up) and STL in cm.
  for out in body.glb body.stl; do
    units=(); [ "$out" = body.stl ] && units=(--units cm)
    /usr/bin/mensura-cli predict --model body.mensura-model --measurements targets.json \
      --out "$out" "${units[@]}" --quiet || fail "mensura-cli predict --out $out"
    if assimp info "$out" >"$out.txt" 2>&1; then
      grep -E '^(Vertices|Faces|Minimum point|Maximum point)' "$out.txt"
      # Stature 1700 mm along Y: the box is 1.7 m (glTF) or 170 cm (STL) tall, to 1 %.
      awk -v want="$([ "$out" = body.glb ] && echo 1.7 || echo 170)" '
        /^Minimum point/ {gsub(/[()]/, ""); lo = $4} /^Maximum point/ {gsub(/[()]/, ""); hi = $4}
        END {h = hi - lo; exit !(h > 0.99 * want && h < 1.01 * want)}' "$out.txt" ||
        fail "assimp: $out is not as tall as the body"
    else
      cat "$out.txt"; fail "assimp info $out"
    fi
  done
  # A set whose bodies were left in metres is refused, saying so.
  cp -r set metres
  for mesh in metres/subjects/*.ply; do
    /usr/bin/mensura-cli convert --in "$mesh" --out "$mesh" --units m --quiet
  done
  if /usr/bin/mensura-cli train --set metres --out m.mensura-model --quiet 2>metres.txt ||
     ! grep -q 'look like metres' metres.txt; then
    cat metres.txt; fail "a set in metres was not refused with advice"
  fi
fi

echo "== package: mensura FILE (a set folder) under xvfb-run"
if [ -f set/manifest.json ] && timeout 600 xvfb-run -a -s "-screen 0 1280x800x24" /usr/bin/mensura \
     "$run/set" --window-screenshot "$run/set.png" --quit >gui-set.log 2>&1 &&
   file "$run/set.png" | grep -q 'PNG image'; then
  file "$run/set.png"
else
  tail -20 gui-set.log; fail "mensura SET --window-screenshot --quit"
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
