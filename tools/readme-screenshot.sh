#!/usr/bin/env bash
# Regenerates the README's picture of the designer, docs/images/designer.png: the whole window
# (sliders, error table, a tall and broad design with the signed-distance-to-the-mean colour
# map) on the built-in population, captured by the designer itself under a virtual X display.
#
#   tools/readme-screenshot.sh [build-dir] [out.png]   defaults: build/release, docs/images/designer.png
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
out=${2:-docs/images/designer.png}

[ -f "$build/CMakeCache.txt" ] || cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "${MENSURA_JOBS:-$(nproc)}" --target mensura
mkdir -p "$(dirname "$out")"
# A fresh settings folder, so the last session's unit and window size do not leak in.
# The model cache stays the user's, so a trained built-in model is reused.
home=$(mktemp -d /tmp/mensura-screenshot.XXXXXX)
trap 'rm -rf "$home"' EXIT
cache=${XDG_CACHE_HOME:-$HOME/.cache}
HOME=$home XDG_CONFIG_HOME=$home/.config XDG_CACHE_HOME=$cache \
  xvfb-run -a -s "-screen 0 1600x1000x24" \
  "$build/app/mensura/mensura" --size 1400x860 --design resources/designs/tall-broad.json --colors mean --unit cm \
  --window-screenshot "$out" --quit
file "$out"
