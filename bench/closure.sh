#!/usr/bin/env bash
# The paper's Table 2 (cycle closure, mm) on the three paper worlds, each with RFID tags and with tags disabled,
# plus what the paper could not measure: ATE against the simulator's ground truth and the tag position error.
#   bash bench/closure.sh [BUILD_DIR] [OUT_DIR] [SIM_SEED] [NOISE]   (seed 1 by default, as in Table 2;
#   NOISE is the simulator's noise profile, ideal by default, or realistic: docs/simulator.md)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-bench/out/closure}
seed=${3:-1}
noise=${4:-ideal}
slamr="$build/app/slamr/slamr"
[ -x "$slamr" ] || { echo "no $slamr: build first" >&2; exit 1; }
mkdir -p "$out"

ate() { awk '/^forward ATE/ { print $4 " / " $7 " / " $10 }' "$1"; }
tags() { awk '/^tag / { e = $(NF-3); s += e; if (e > m) m = e; n++ } END { if (n) printf "%.1f / %.1f (%d tags)", s / n, m, n; else print "—" }' "$1"; }

echo "| world | drive | readings | paper (mm) | cycle closure, tags (mm) | cycle closure, no tags (mm) | ATE mean/rms/max, tags (mm) | ATE mean/rms/max, no tags (mm) | tag error mean/max (mm) |"
echo "|---|---|---|---|---|---|---|---|---|"
row() {  # row WORLD DRIVE PAPER_MM
  local w=$1 d=$2 paper=$3
  "$slamr" closure --world "$w" --drive "$d" --sim-seed "$seed" --noise "$noise" -o "$out/$d" > "$out/$d.txt"
  "$slamr" closure --world "$w" --drive "$d" --sim-seed "$seed" --noise "$noise" -o "$out/$d-notags" --no-tags > "$out/$d-notags.txt"
  local readings closure closure_off
  readings=$(awk '/^readings/ { print $2 }' "$out/$d.txt")
  closure=$(awk '/^cycle closure error/ { print $4 }' "$out/$d.txt")
  closure_off=$(awk '/^cycle closure error/ { print $4 }' "$out/$d-notags.txt")
  echo "| $w | $d | $readings | $paper | $closure | $closure_off | $(ate "$out/$d.txt") | $(ate "$out/$d-notags.txt") | $(tags "$out/$d.txt") |"
}
row empty_square empty_square 47.39
row square_8_objects square_8_objects_cycle 21.37
row semi_rectangular semi_rectangular_cycle 25.29
