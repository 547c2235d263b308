#!/bin/sh
# Builds the libFuzzer targets with clang in their own folder and runs each for a bounded time.
#   scripts/fuzz.sh [BUILD_DIR [SECONDS [TARGET...]]]   (defaults: build-fuzz, 300, all four)
# FUZZ_FLAGS adds libFuzzer options (e.g. FUZZ_FLAGS=-max_len=4096).
# Each target starts from the committed seeds (tests/fuzz/corpus/<target>) and keeps what it
# finds in BUILD_DIR/corpus/<target>; a crash, leak, timeout or UB report leaves its input in
# BUILD_DIR/artifacts/ and makes the script fail. Copy such an input to
# tests/fuzz/regressions/<target>/ with the fix: make test replays those folders.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build-fuzz}
seconds=${2:-300}
[ $# -gt 2 ] && shift 2 && targets="$*" || targets="case time_history spectrum gmsh"
jobs=${JOBS:-$(nproc)}

if ! command -v clang++ >/dev/null 2>&1; then
  echo "fuzz: clang++ not found (apt-get install clang); skipped" >&2
  exit 0
fi
mkdir -p "$build"
cmake -S "$root/tests/fuzz/clang" -B "$build" -DCMAKE_CXX_COMPILER=clang++ >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "$jobs" >"$build/build.log" 2>&1 || { tail -40 "$build/build.log"; exit 1; }

status=0
for t in $targets; do
  mkdir -p "$build/corpus/$t" "$build/artifacts"
  dict=""
  [ -f "$root/tests/fuzz/$t.dict" ] && dict="-dict=$root/tests/fuzz/$t.dict"
  # -timeout: one input may take 10 s at most (a hang is a bug); -rss_limit_mb: 2 GB.
  if "$build/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$build/artifacts/$t-" $dict ${FUZZ_FLAGS:-} \
      "$build/corpus/$t" "$root/tests/fuzz/corpus/$t" >"$build/fuzz_$t.log" 2>&1; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build/fuzz_$t.log")
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$build/fuzz_$t.log")
    echo "fuzz_$t: $runs executions in ${seconds} s ($rate/s), no crash, leak, hang or UB"
  else
    echo "fuzz_$t: FAILED; see $build/fuzz_$t.log and $build/artifacts/" >&2
    grep -E "^(==[0-9]+==ERROR|SUMMARY|.*runtime error|.*deadly signal|.*Test unit written)" \
      "$build/fuzz_$t.log" | head -10 >&2 || true
    status=1
  fi
done
exit $status
