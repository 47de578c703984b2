#!/usr/bin/env bash
# Wall clock of `slamr map` on the public CARMEN logs, one binary against another, in alternating rounds (the
# machine may be shared: alternating spreads its load over both alike). Checks that both give the same outputs
# as their own previous round (bit-identical run to run) and reports whether the two binaries agree.
#   bash bench/map_speed.sh NEW_SLAMR [BASE_SLAMR] [ROUNDS] [OUT_DIR]
# Prints per log and binary: median and worst wall (s), median real-time factor (data duration ÷ wall), median
# CPU time (user + sys, s: with the back end on its own thread it exceeds the wall).
# SLAMR_SPEED_NEW_ARGS adds arguments to the new binary's runs (e.g. "--loop-lag 5"); SLAMR_SPEED_LOGS picks logs.
set -euo pipefail
cd "$(dirname "$0")/.."
new=${1:?usage: bench/map_speed.sh NEW_SLAMR [BASE_SLAMR] [ROUNDS] [OUT_DIR]}
base=${2:-}
rounds=${3:-5}
out=${4:-bench/out/map_speed}
data=${SLAMR_DATASETS_DIR:-../shared/datasets}
logs=${SLAMR_SPEED_LOGS:-intel fr079 mit-csail}
[ -d "$data" ] || { echo "no datasets at $data (see README: Datasets)" >&2; exit 1; }
mkdir -p "$out"
binaries=(new)
[ -n "$base" ] && binaries+=(base)

run() {  # run LABEL BINARY LOG ROUND -> appends "wall cpu duration" to OUT/LABEL-LOG.times
  local label=$1 bin=$2 log=$3 round=$4 dir="$out/$1-$3-$4" extra=()
  [ "$label" = new ] && read -r -a extra <<< "${SLAMR_SPEED_NEW_ARGS:-}"
  rm -rf "$dir"
  /usr/bin/time -f "%e %U %S" -o "$dir.time" "$bin" map -q "$data/$log.clf" -o "$dir" "${extra[@]}" 2> "$dir.stderr"
  local duration
  duration=$(awk '!/^#/ { if (!n++) first = $1; last = $1 } END { print last - first }' "$dir/trajectory.txt")
  awk -v d="$duration" '{ print $1, $2 + $3, d }' "$dir.time" >> "$out/$label-$log.times"
  if [ "$round" -gt 1 ]; then  # bit-identical to the first round of the same binary
    cmp -s "$dir/trajectory.txt" "$out/$label-$log-1/trajectory.txt" && cmp -s "$dir/map.pgm" "$out/$label-$log-1/map.pgm" \
      || echo "$label $log: round $round differs from round 1" >&2
  fi
  [ "$round" -gt 1 ] && rm -rf "$dir"
  return 0
}

for log in $logs; do
  for label in "${binaries[@]}"; do rm -f "$out/$label-$log.times"; done
  for round in $(seq 1 "$rounds"); do
    # Alternate which binary goes first, so neither always runs on a warm (or a loaded) machine.
    if [ $((round % 2)) -eq 1 ]; then order=("${binaries[@]}"); else order=($(printf '%s\n' "${binaries[@]}" | tac)); fi
    for label in "${order[@]}"; do
      bin=$new
      [ "$label" = base ] && bin=$base
      run "$label" "$bin" "$log" "$round"
    done
  done
done

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
echo "| log | binary | wall median (s) | wall worst (s) | real-time factor, median | CPU median (s) | rounds |"
echo "|---|---|---|---|---|---|---|"
for log in $logs; do
  for label in "${binaries[@]}"; do
    f="$out/$label-$log.times"
    wall=$(cut -d' ' -f1 "$f" | median)
    worst=$(cut -d' ' -f1 "$f" | sort -g | tail -1)
    cpu=$(cut -d' ' -f2 "$f" | median)
    duration=$(head -1 "$f" | cut -d' ' -f3)
    rtf=$(awk -v d="$duration" -v w="$wall" 'BEGIN { printf "%.0f", d / w }')
    echo "| $log | $label | $wall | $worst | ${rtf}× | $cpu | $(wc -l < "$f") |"
  done
  if [ -n "$base" ]; then
    cmp -s "$out/new-$log-1/trajectory.txt" "$out/base-$log-1/trajectory.txt" && echo "$log: new and base trajectories identical" >&2 \
      || echo "$log: new and base trajectories differ" >&2
  fi
done
