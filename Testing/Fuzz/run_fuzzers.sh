#!/usr/bin/env bash
# Runs every fuzz target of a QUADLAYOUT_BUILD_FUZZERS build tree for a bounded time and fails
# on any crash, leak, sanitizer report or hang (an input slower than 10 s), printing the input
# that did it (its path, and its first bytes in hex). Prints executions and executions per second.
#   Testing/Fuzz/run_fuzzers.sh BUILD_DIR [SECONDS_PER_TARGET (default 15)]
# Each target starts from the seeds of BUILD_DIR/Testing/Fuzz/seeds (build the target
# QuadLayoutFuzzCorpus first) and keeps what it finds in BUILD_DIR/Testing/Fuzz/runs/<target>.
set -uo pipefail
build=$1
seconds=${2:-15}
fuzz="$build/Testing/Fuzz"
declare -A seeds=([FuzzOFFReader]=off [FuzzOBJReader]=obj [FuzzValidator]=validator
  [FuzzPipeline]=off)
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:symbolize=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for target in FuzzOFFReader FuzzOBJReader FuzzValidator FuzzPipeline; do
  run="$fuzz/runs/$target"
  rm -rf "$run/artifacts"
  mkdir -p "$run/corpus" "$run/artifacts"
  "$build/bin/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
    -print_final_stats=1 -artifact_prefix="$run/artifacts/" "$run/corpus" \
    "$fuzz/seeds/${seeds[$target]}" > "$run/log" 2>&1
  code=$?
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$run/log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$run/log")
  echo "== $target: ${executions:-?} executions in ${seconds} s, ${rate:-?} per second, exit $code"
  artifacts=$(find "$run/artifacts" -type f)
  if [ "$code" -ne 0 ] || [ -n "$artifacts" ]; then
    status=1
    grep -E "ERROR|SUMMARY|invariant broken|runtime error|ALARM|Test unit written" "$run/log" |
      head -20
    for a in $artifacts; do
      echo "-- input saved as $a ($(stat -c %s "$a") bytes); first bytes:"
      head -c 512 "$a" | od -A d -c | head -20
    done
  fi
done
exit $status
