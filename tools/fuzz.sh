#!/usr/bin/env bash
# Builds the libFuzzer targets (--preset fuzz: clang, ASan, UBSan) and runs each for a bounded
# time, failing on the first crash, sanitizer report, leak, hang or out-of-memory. The CI step
# of issue 8; run locally for longer sessions.
#
#   tools/fuzz.sh [seconds-per-target] [target...]     default: 30 s, every target
#
# Each target starts from its seed folders (tests/data, listed in tests/fuzz/CMakeLists.txt)
# and the regression inputs in tests/fuzz/corpus/<target>/, and keeps what it learns in
# build/fuzz/corpus/<target>/ for the next run. A crashing input is saved as
# build/fuzz/findings/<target>/crash-*: copy it into tests/fuzz/corpus/<target>/ once fixed,
# so FuzzReplayTest keeps it fixed. Environment: MENSURA_JOBS (build jobs, default nproc),
# MENSURA_FUZZ_BUILD (build folder, default build/fuzz).
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-30}
shift || true
build=${MENSURA_FUZZ_BUILD:-build/fuzz}
jobs=${MENSURA_JOBS:-$(nproc)}

echo "== fuzz: configure, build"
cmake --preset fuzz -B "$build" >/dev/null
cmake --build "$build" --target fuzzers -j "$jobs"

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for list in "$build"/tests/fuzz/seeds/*.txt; do # one per target, written by CMake
    name=${list##*/}
    targets+=("${name%.txt}")
  done
fi

failed=()
for target in "${targets[@]}"; do
  exe="$build/tests/fuzz/fuzz-$target"
  corpus="$build/corpus/$target"
  findings="$build/findings/$target"
  mkdir -p "$corpus" "$findings"
  seeds=()
  while IFS= read -r folder; do
    [ -d "$folder" ] && seeds+=("$folder")
  done <"$build/tests/fuzz/seeds/$target.txt"
  options=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536
           -print_final_stats=1 -artifact_prefix="$findings/")
  dict="tests/fuzz/dict/$target.dict"
  [ -f "$dict" ] && options+=(-dict="$dict")
  echo "== fuzz-$target: ${seconds} s"
  log="$findings/last-run.log"
  if ! "$exe" "${options[@]}" "$corpus" "${seeds[@]}" >"$log" 2>&1; then
    failed+=("$target")
    echo "FAILED: fuzz-$target; the input is in $findings/, the log:"
    tail -n 60 "$log"
  fi
  grep -E '^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' "$log" |
    tr '\n' ' ' || true
  echo
done

if [ ${#failed[@]} -gt 0 ]; then
  echo "== fuzz: ${#failed[@]} target(s) failed: ${failed[*]}"
  exit 1
fi
echo "== fuzz: all ${#targets[@]} target(s) ran ${seconds} s without a defect"
