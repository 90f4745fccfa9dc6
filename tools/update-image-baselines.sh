#!/usr/bin/env bash
# Takes the pictures of the last image test run as the new baselines. Run the tests first
# (ctest --test-dir BUILD -L image), look at each picture in BUILD/tests/render/image-baselines/,
# then:  tools/update-image-baselines.sh BUILD
set -euo pipefail
build="${1:?usage: tools/update-image-baselines.sh BUILD_DIR}"
pictures="$build/tests/render/image-baselines"
baselines="$(dirname "$0")/../tests/data/baselines"
shopt -s nullglob
found=("$pictures"/*.png)
[ ${#found[@]} -gt 0 ] || { echo "no pictures in $pictures: run ctest -L image first" >&2; exit 1; }
mkdir -p "$baselines"
for p in "${found[@]}"; do
  cp "$p" "$baselines/"
  echo "baseline: $baselines/$(basename "$p")"
done
