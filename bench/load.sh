#!/usr/bin/env bash
# Issue 7's load run: `slamr sim` at 20x real time for 30 simulated minutes into the workstation's live
# pipeline (real drivers over ptys, bounded queue, SLAM worker). Prints queue depth, drops, scans and RSS every
# 5 s and writes them to bench/out/load.csv.
#   bash bench/load.sh [BUILD_DIR] [SPEED] [SIM_MINUTES]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
speed="${2:-20}"
minutes="${3:-30}"
cmake --build "$build" --target pipeline_load slamr
mkdir -p bench/out
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
PATH="$PWD/$build/app/slamr:$PATH" QT_QPA_PLATFORM=offscreen \
  "$build/bench/pipeline_load" --speed "$speed" --sim-minutes "$minutes" --csv bench/out/load.csv
