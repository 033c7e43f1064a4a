#!/usr/bin/env bash
# Runs every libFuzzer target of BUILD for SECONDS each, and prints per target its executions, coverage,
# corpus and any crash, leak, hang (over 1 s per input) or UB report, with the failing input's path.
# Exits 1 when a target found something or could not start (its log is printed then).
# usage: run_fuzzers.sh BUILD SECONDS [TARGET...]   (default: every fuzz_* program in BUILD/tests/fuzz)
#
# On a loaded machine a run may stall for a second in ASan's allocator on an input that takes
# milliseconds: a timeout counts as a hang only when the input, run again on its own, times out three
# times out of three.
# Otherwise it is set aside under artifacts/unreproduced/ and the fuzzer goes on for the time left.
set -uo pipefail
build=$1 seconds=$2
shift 2
src=$(cd "$(dirname "$0")" && pwd)
targets=${*:-$(cd "$build/tests/fuzz" 2>/dev/null && ls fuzz_* 2>/dev/null | sed 's/^fuzz_//')}
[ -n "$targets" ] || { echo "no fuzz targets in $build/tests/fuzz: did the fuzz build fail?"; exit 1; }
status=0
for name in $targets; do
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
  if [ $failed = 1 ] || [ -n "$found" ]; then
    status=1
    echo "fuzz_$name: FAILED"
    grep -E '^==[0-9]+==ERROR|SUMMARY:|runtime error:|fuzz check failed|Test unit written to' "$log" | head -20
    [ $runs = 0 ] && { echo "--- $log"; tail -40 "$log"; }
    for f in $found; do echo "  input: $artifacts$f"; done
  fi
  echo "fuzz_$name: $runs executions, ${cov:-no coverage}, $(ls "$corpus" | wc -l) inputs in $corpus"
done
exit $status
