#!/usr/bin/env bash
# Runs every libFuzzer target of BUILD for SECONDS each, and prints per target its executions, coverage,
# corpus and any crash, leak, hang (over 1 s per input) or UB report, with the failing input's path.
# Exits 1 when a target found something or could not start (its log is printed then).
# usage: [FUZZ_JOBS=N] run_fuzzers.sh BUILD SECONDS [TARGET...]   (default: every fuzz_* program but the
# fuzz_replay_* regression replays, in BUILD/tests/fuzz; N targets at a time, default 1)
#
# On a loaded machine a run may stall for a second in ASan's allocator on an input that takes
# milliseconds: a timeout counts as a hang only when the input, run again on its own, times out three
# times out of three.
# Otherwise it is set aside under artifacts/unreproduced/ and the fuzzer goes on for the time left.
set -uo pipefail
build=$1 seconds=$2
shift 2
src=$(cd "$(dirname "$0")" && pwd)
targets=${*:-$(cd "$build/tests/fuzz" 2>/dev/null && ls fuzz_* 2>/dev/null | grep -v "^fuzz_replay_" | sed "s/^fuzz_//")}
[ -n "$targets" ] || { echo "no fuzz targets in $build/tests/fuzz: did the fuzz build fail?"; exit 1; }
# fuzz_one NAME: one target for SECONDS; prints its summary, returns 1 on a finding or when it never started.
fuzz_one() {
  local name=$1 exe corpus artifacts log seeds runs end failed rc n t cov found
  exe=$build/tests/fuzz/fuzz_$name
  corpus=$build/fuzz/corpus/$name    # what the fuzzer adds; the seeds under tests/ stay as they are
  artifacts=$build/fuzz/artifacts/$name/
  log=$build/fuzz/$name.log
  mkdir -p "$corpus" "$artifacts/unreproduced"
  seeds=("$src/corpus/$name")
  [ -d "$src/regressions/$name" ] && seeds+=("$src/regressions/$name")
  echo "fuzz_$name: ${seeds[*]#$src/} for ${seconds}s"
  : >"$log"
  runs=0 end=$((SECONDS + seconds)) failed=0
  while [ $SECONDS -lt $end ] && [ $failed = 0 ]; do
    # -timeout=1: an input that takes over a second is a hang. The memory caps make a tiny file that asks
    # for a huge allocation a finding too.
    "$exe" -max_total_time=$((end - SECONDS)) -timeout=1 -rss_limit_mb=1536 -malloc_limit_mb=512 \
      -print_final_stats=1 -artifact_prefix="$artifacts" "$corpus" "${seeds[@]}" >>"$log" 2>&1
    rc=$?
    n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    [ -n "$n" ] || { failed=1; break; }   # it never got going: the log says why
    runs=$((runs + n))
    sed -i 's/^stat::number_of_executed_units:/stat::counted_executed_units:/' "$log"
    [ $rc = 0 ] && break
    failed=1
    for t in "$artifacts"timeout-*; do
      [ -e "$t" ] || continue
      if "$exe" -timeout=1 "$t" >>"$log" 2>&1 || "$exe" -timeout=1 "$t" >>"$log" 2>&1 ||
        "$exe" -timeout=1 "$t" >>"$log" 2>&1; then
        echo "fuzz_$name: a timeout that did not recur on its own (machine load), set aside: $(basename "$t")"
        mv "$t" "$artifacts/unreproduced/"
        failed=0
      fi
    done
  done
  cov=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$log" | tail -1)
  found=$(cd "$artifacts" && ls -p | grep -v /)
  local status=0
  if [ $failed = 1 ] || [ -n "$found" ]; then
    status=1
    echo "fuzz_$name: FAILED"
    grep -E '^==[0-9]+==ERROR|SUMMARY:|runtime error:|fuzz check failed|Test unit written to' "$log" | head -20
    [ $runs = 0 ] && { echo "--- $log"; tail -40 "$log"; }
    for f in $found; do echo "  input: $artifacts$f"; done
  fi
  echo "fuzz_$name: $runs executions, ${cov:-no coverage}, $(ls "$corpus" | wc -l) inputs in $corpus"
  return $status
}

# FUZZ_JOBS targets at a time (one core each; default 1), each for the whole SECONDS. Their summaries are
# printed in the order of the targets once a batch is done.
jobs=${FUZZ_JOBS:-1}
set -- $targets
status=0
while [ $# -gt 0 ]; do
  batch=()
  while [ $# -gt 0 ] && [ ${#batch[@]} -lt "$jobs" ]; do batch+=("$1"); shift; done
  if [ ${#batch[@]} = 1 ]; then
    fuzz_one "${batch[0]}" || status=1
    continue
  fi
  for name in "${batch[@]}"; do
    mkdir -p "$build/fuzz"
    (fuzz_one "$name" >"$build/fuzz/$name.summary" 2>&1) &
  done
  for name in "${batch[@]}"; do wait -n || status=1; done
  for name in "${batch[@]}"; do cat "$build/fuzz/$name.summary"; done
done
exit $status
