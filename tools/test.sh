#!/usr/bin/env bash
# Builds Mensura and runs the whole test suite: the Release build (with assertions), then the
# same suite under AddressSanitizer + UndefinedBehaviorSanitizer, then the fuzzers for 30 s each
# (tools/fuzz.sh) and the Debian package check (tools/package-test.sh). Installs missing Debian
# packages first. Run from anywhere, as root or with sudo.
set -euo pipefail
cd "$(dirname "$0")/.."

tools/install-deps.sh test
jobs=$(nproc)

for preset in release asan; do
  echo "== $preset: configure, build, test"
  cmake --preset "$preset"
  cmake --build --preset "$preset" -j "$jobs"
  ctest --preset "$preset" -j "$jobs"
done

tools/fuzz.sh 30
tools/package-test.sh build/release
