#!/usr/bin/env bash
# The live path measured as the operator uses it (issue 14): `slamr live` runs the simulator on pseudo-terminals,
# the real drivers and the workstation's SLAM worker, in real time or faster, optionally with a second process
# burning both cores. Each run is then scored against the simulator's ground truth through `slamr closure` on the
# run's own recording (its forward run is the live trajectory, checked pose by pose), which also gives the paper's
# cycle closure. Prints one markdown row per world and condition: median and worst of every figure.
#   bash bench/live.sh [BUILD_DIR] [OUT_DIR] [RUNS] [FAST_SCALE] [WORLDS...]
# RUNS per world and condition (default 10), FAST_SCALE the fast time scale (default 10). Conditions: 1x idle,
# 1x loaded, fast idle, fast loaded: RUNS / 2 runs each at 1x and at FAST_SCALE, half of each under load.
# WORLDS are world:drive pairs (default: the paper's three rooms and office_loop).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-bench/out/live}
runs=${3:-10}
fast=${4:-10}
shift $(( $# < 4 ? $# : 4 ))
worlds=("$@")
[ ${#worlds[@]} -gt 0 ] || worlds=(empty_square:empty_square square_8_objects:square_8_objects_cycle
                                    semi_rectangular:semi_rectangular_cycle office_loop:office_loop)
slamr="$build/app/slamr/slamr"
[ -x "$slamr" ] || { echo "no $slamr: build first" >&2; exit 1; }
mkdir -p "$out"

burn_pids=()
start_load() { for _ in 1 2; do (while :; do :; done) & burn_pids+=($!); done; }
stop_load() { [ ${#burn_pids[@]} -gt 0 ] && kill "${burn_pids[@]}" 2>/dev/null; wait "${burn_pids[@]}" 2>/dev/null || true; burn_pids=(); }
trap stop_load EXIT

# One run: the live run, then its recording scored offline. Appends a line of figures to $out/runs.tsv.
one_run() {  # WORLD DRIVE SEED SCALE LOAD
  local w=$1 d=$2 seed=$3 scale=$4 load=$5 dir="$out/$1-s$3-x$4-$5"
  [ "$load" = loaded ] && start_load
  "$slamr" live --world "$w" --drive "$d" --sim-seed "$seed" --time-scale "$scale" -q -o "$dir" > "$dir.live.txt" 2>&1 ||
    { stop_load; echo "live run failed: $dir (see $dir.live.txt)" >&2; return 1; }
  stop_load
  "$slamr" closure "$dir/recording.clf" --ground-truth "$dir/ground_truth.txt" -o "$dir/closure" > "$dir/closure.txt"
  python3 bench/live_score.py "$dir" "$w" "$scale" "$load" >> "$out/runs.tsv"
}

: > "$out/runs.tsv"
for pair in "${worlds[@]}"; do
  w=${pair%%:*} d=${pair#*:}
  for i in $(seq 1 "$runs"); do
    scale=1; [ $(( (i - 1) % 2 )) = 1 ] && scale=$fast
    load=idle; [ $(( ((i - 1) / 2) % 2 )) = 1 ] && load=loaded
    one_run "$w" "$d" "$i" "$scale" "$load"
  done
done
python3 bench/live_score.py --table "$out/runs.tsv"
