#!/usr/bin/env bash
# Accuracy and speed of `slamr map` on the public CARMEN datasets, with Kümmerle et al. relations where published.
#   bash bench/datasets.sh [BUILD_DIR] [OUT_DIR]
# Reads ../shared/datasets in place. Prints one markdown row per dataset (and its raw-odometry floor);
# full outputs (maps, trajectories, metric text, /usr/bin/time -v) go to OUT_DIR (default bench/out, not committed).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-bench/out}
data=${SLAMR_DATASETS_DIR:-../shared/datasets}
slamr="$build/app/slamr/slamr"
[ -x "$slamr" ] || { echo "no $slamr: build first (bash .ci/bootstrap test)" >&2; exit 1; }
[ -d "$data" ] || { echo "no datasets at $data (see README: Datasets)" >&2; exit 1; }
mkdir -p "$out"

metric() {  # metric FILE "Abs translational" -> "mean ± std"
  awk -v key="$2" 'index($0, key) == 1 { print $(NF-3) " ± " $(NF-1) }' "$1"
}

run_one() {  # run_one NAME LOG RELATIONS|- [extra slamr map args]
  local name=$1 log=$2 relations=$3; shift 3
  local dir="$out/$name"
  mkdir -p "$dir"
  /usr/bin/time -v "$slamr" map "$data/$log" -o "$dir" "$@" 2> "$dir/stderr.txt" || { cat "$dir/stderr.txt" >&2; return 1; }
  local wall rss summary rtf
  summary=$(grep -E "scans, .* s of data" "$dir/stderr.txt" | tail -1)
  wall=$(echo "$summary" | sed -E 's/.* in ([0-9.]+) s .*/\1/')
  rtf=$(echo "$summary" | sed -E 's/.*\(([0-9]+)x real time\).*/\1/')
  rss=$(awk '/Maximum resident set size/ { printf "%.0f", $NF / 1024 }' "$dir/stderr.txt")
  local closures
  closures=$(sed -nE 's/^loop closures: ([0-9]+) accepted, ([0-9]+) consistent.*/\1 \/ \2/p' "$dir/stderr.txt")
  local trans="—" rot="—" strans="—" srot="—"
  if [ "$relations" != "-" ]; then
    "$slamr" eval --relations "$data/$relations" "$dir/trajectory.txt" > "$dir/metric.txt"
    trans=$(metric "$dir/metric.txt" "Abs translational")
    rot=$(metric "$dir/metric.txt" "Abs rotational")
    strans=$(metric "$dir/metric.txt" "Sqr translational")
    srot=$(metric "$dir/metric.txt" "Sqr rotational")
  fi
  echo "| $name | $trans | $rot | $strans | $srot | $wall | ${rtf}× | $rss | ${closures:-—} |"
}

echo "| run | abs trans. error (m) | abs rot. error (deg) | sqr trans. (m²) | sqr rot. (deg²) | wall (s) | real-time factor | peak RSS (MB) | loop closures accepted / consistent |"
echo "|---|---|---|---|---|---|---|---|---|"
run_one intel intel.clf intel.relations
run_one intel-odometry intel.clf intel.relations --odometry-only
run_one fr079 fr079.clf fr079.relations
run_one fr079-odometry fr079.clf fr079.relations --odometry-only
run_one mit-csail mit-csail.clf -
