#!/usr/bin/env bash
# Do the long-range options generalise from one log to the other? (issue 15, "Long-range logs")
#   bash bench/leave_one_out.sh [BUILD_DIR] [OUT_DIR]
# For each tuning log (Intel, then fr079): start from the shipped defaults and choose, one option at a time in
# the order below, the value of its candidates that gives the lowest mean translational error (Kümmerle
# relations) on that log alone; then score the chosen options on the other log, which played no part in the
# choice. Prints the choices and a markdown table: each log's error with the defaults, with the options it chose
# itself, and with the options the other log chose. Each run is deterministic; the errors do not depend on load.
# Reads ../shared/datasets in place; outputs go to OUT_DIR (default bench/out/leave_one_out, not committed).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-bench/out/leave_one_out}
data=${SLAMR_DATASETS_DIR:-../shared/datasets}
slamr="$build/app/slamr/slamr"
[ -x "$slamr" ] || { echo "no $slamr: build first" >&2; exit 1; }
for f in intel.clf intel.relations fr079.clf fr079.relations; do
  [ -f "$data/$f" ] || { echo "no $data/$f (see README: Datasets)" >&2; exit 1; }
done
mkdir -p "$out"

# The options a long-range front end and its loop search are most sensitive to, each with candidates around its
# default (the default first). One pass of coordinate descent: cheap (2 runs per option), and it is a choice.
options=(
  "--long-range-match-weak-ratio 0.07 0.04 0.12"
  "--hole-width 0.5 0.3 0.8"
  "--sequential-sigma-xy 0.02 0.01 0.04"
  "--loop-min-score 0.5 0.45 0.55"
  "--loop-sigma-xy 0.05 0.03 0.08"
  "--keyframe-travel 0.2 0.1 0.4"
)

error_of() {  # LOG ARGS... -> the mean translational error in m (cached by log and arguments)
  local log=$1
  shift
  local key dir
  key=$(echo "$log $*" | md5sum | cut -c1-12)
  dir="$out/runs/$key"
  if [ ! -f "$dir/error" ]; then
    mkdir -p "$dir"
    echo "$log $*" >"$dir/args"
    "$slamr" map "$data/$log.clf" -o "$dir" -q "$@" 2>"$dir/stderr.txt" || { cat "$dir/stderr.txt" >&2; return 1; }
    "$slamr" eval --relations "$data/$log.relations" "$dir/trajectory.txt" >"$dir/metric.txt"
    awk 'index($0, "Abs translational") == 1 { print $(NF-3) }' "$dir/metric.txt" >"$dir/error"
  fi
  cat "$dir/error"
}

choose_on() {  # LOG -> the chosen arguments, one "--flag value" per line (progress on stderr)
  local log=$1 chosen=() entry flag default value best best_error e
  for entry in "${options[@]}"; do
    read -r flag default _ <<<"$entry"
    best=$default
    best_error=$(error_of "$log" "${chosen[@]}" "$flag" "$default")
    for value in $(echo "$entry" | cut -d' ' -f3-); do
      e=$(error_of "$log" "${chosen[@]}" "$flag" "$value")
      echo "  $log $flag $value: $e m (best so far $best $best_error)" >&2
      if awk -v a="$e" -v b="$best_error" 'BEGIN { exit !(a < b) }'; then best=$value best_error=$e; fi
    done
    chosen+=("$flag" "$best")
  done
  printf '%s\n' "${chosen[@]}"
}

echo "choosing on intel" >&2
mapfile -t on_intel < <(choose_on intel)
echo "choosing on fr079" >&2
mapfile -t on_fr079 < <(choose_on fr079)

echo "chosen on intel: ${on_intel[*]}"
echo "chosen on fr079: ${on_fr079[*]}"
echo
echo "| log | defaults (m) | options chosen on this log (m) | options chosen on the other log (m) | other / self |"
echo "|---|---|---|---|---|"
for log in intel fr079; do
  if [ "$log" = intel ]; then self=("${on_intel[@]}") other=("${on_fr079[@]}"); else self=("${on_fr079[@]}") other=("${on_intel[@]}"); fi
  d=$(error_of "$log")
  s=$(error_of "$log" "${self[@]}")
  o=$(error_of "$log" "${other[@]}")
  echo "| $log | $d | $s | $o | $(awk -v o="$o" -v s="$s" 'BEGIN { printf "%.3f", o / s }') |"
done
