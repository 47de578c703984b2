#!/bin/bash
# Runs every fuzz target in turn (one at a time: the machine has 2 shared cores) for SECONDS each,
# growing a scratch corpus in the build tree and printing each target's exec count and outcome.
#   fuzz/run_fuzzers.sh [SECONDS] [TARGET...]      (after: cmake --preset fuzz && cmake --build --preset fuzz)
# FUZZ_TIMEOUT (seconds, default 10) is libFuzzer's per-input wall-clock limit: raise it on a loaded machine,
# where a starved process can spend more than 10 s of wall time on an input that needs 0.3 s of CPU.
set -u
here="$(cd "$(dirname "$0")" && pwd)"
build="${SLAMR_FUZZ_BUILD:-$here/../build-fuzz}/fuzz"
seconds="${1:-60}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(scip2_host scip2_device id12 p2os carmen_lines carmen_reader tag_csv trajectory map_yaml pgm
           relations world drive_script measurement_blob session_file)
fi
status=0
for t in "${targets[@]}"; do
  mkdir -p "$build/run/$t" "$build/artifacts/$t"
  log="$build/run/$t.log"
  max_len=8192
  [ "$t" = session_file ] && max_len=32768  # a session seed is a whole SQLite file (10 kB)
  "$build/fuzz_$t" -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 -max_len="$max_len" -print_final_stats=1 \
      -artifact_prefix="$build/artifacts/$t/" "$build/run/$t" "$here/corpus/$t" > "$log" 2>&1
  rc=$?
  runs=$(grep -m1 'stat::number_of_executed_units' "$log" | awk '{print $2}')
  cov=$(grep -E '^#[0-9]+.*(DONE|cov:)' "$log" | tail -1 | sed -E 's/.*cov: ([0-9]+).*/\1/')
  if [ $rc -eq 0 ]; then
    echo "$t: ok, ${runs:-?} runs, cov ${cov:-?}"
  else
    status=1
    echo "$t: FAILED (exit $rc) after ${runs:-?} runs; see $log and $build/artifacts/$t/"
  fi
done
exit $status
