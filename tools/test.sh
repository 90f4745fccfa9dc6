#!/usr/bin/env bash
# Builds Mensura and runs the whole test suite: the Release build (with assertions) and its
# tests, the Debian package check on that build (tools/package-test.sh), the same suite under
# AddressSanitizer + UndefinedBehaviorSanitizer (but the tests labelled heavy, see
# docs/testing.md), then the fuzzers for 20 s each (tools/fuzz.sh). Installs missing Debian
# packages first. Run from anywhere, as root or with sudo. Every stage runs even when an
# earlier one failed, so one run shows every failure; the exit status is non-zero if any
# stage failed.
set -uo pipefail
cd "$(dirname "$0")/.."

tools/install-deps.sh test || exit 1
jobs=$(nproc)
failed=()

stage() { # stage NAME COMMAND...: runs and times one stage, remembering a failure
  local name=$1 start=$SECONDS
  shift
  echo "== $name"
  if "$@"; then
    echo "== $name: passed ($((SECONDS - start)) s)"
  else
    echo "== $name: FAILED ($((SECONDS - start)) s)"
    failed+=("$name")
  fi
}
suite() { # suite PRESET: configure, build and test one preset
  cmake --preset "$1" && cmake --build --preset "$1" -j "$jobs" && ctest --preset "$1" -j "$jobs"
}

stage release suite release
stage package tools/package-test.sh build/release
stage asan suite asan
stage fuzz tools/fuzz.sh 20

if [ ${#failed[@]} -gt 0 ]; then
  echo "FAILED stages: ${failed[*]}"
  exit 1
fi
echo "All stages passed ($SECONDS s)."
