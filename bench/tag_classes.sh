#!/usr/bin/env bash
# Tag error by where the tagged object stands (issue 15's label placement): generated worlds of the TUNING split
# only, through `slamr closure --world FILE --drive FILE` with tags, and each read tag's error (label against the
# object's true centre) tabulated by class: cylinder, free-standing box, box against a wall (1 m long or less),
# long box against a wall (over 1 m), corner cabinet.
#
#   bash bench/tag_classes.sh [BUILD_DIR] [OUT_DIR] [NOISE] [SEEDS] [NOISE_SEEDS] [JOBS]
#     NOISE        ideal or realistic (default realistic)
#     SEEDS        world seeds, within the tuning split 1-20 (default "1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20")
#     NOISE_SEEDS  simulator seeds (default "1 2 3")
#     JOBS         closure runs at once, 1 or 2 (default 2)
# Runs already in OUT_DIR are kept (resume); delete OUT_DIR to start afresh. The reporting split (1001-1020) is
# refused: it is never used to choose anything (bench/generalisation.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-bench/out/tag_classes}
noise=${3:-realistic}
seeds=${4:-$(seq 1 20)}
noise_seeds=${5:-1 2 3}
jobs=${6:-2}
KINDS=(room lshape ushape corridor office mixed)  # as bench/generalisation.sh: seed s is KINDS[s % 6]
slamr="$build/app/slamr/slamr"
[ -x "$slamr" ] || { echo "no $slamr: build first (ninja -C $build slamr)" >&2; exit 1; }
[ "$jobs" -le 2 ] || { echo "JOBS must be 1 or 2 (shared cores)" >&2; exit 1; }
for s in $seeds; do
  { [ "$s" -ge 1 ] && [ "$s" -le 20 ]; } || { echo "seed $s is not in the tuning split (1-20)" >&2; exit 1; }
done
out="$out/$noise"
mkdir -p "$out/worlds" "$out/runs"
runs="$out/runs.list"
: > "$runs"
for s in $seeds; do
  kind=${KINDS[$((s % 6))]}
  [ -f "$out/worlds/gen_${kind}_$s.world" ] ||
    "$slamr" world generate --seed "$s" --kind "$kind" -o "$out/worlds" > "$out/worlds/gen_${kind}_$s.check"
  for n in $noise_seeds; do echo "gen_${kind}_$s $n" >> "$runs"; done
done
run_one() {  # NAME NOISE_SEED; a run whose figures are already there is kept
  local name=$1 n=$2
  grep -q '^cycle closure error' "$OUT/runs/$name-s$n.txt" 2>/dev/null && return 0
  "$SLAMR" closure --world "$OUT/worlds/$name.world" --drive "$OUT/worlds/$name.drive" --sim-seed "$n" \
    --noise "$NOISE" -o "$OUT/runs/$name-s$n" > "$OUT/runs/$name-s$n.txt" 2>&1 || echo "FAILED $name $n" >&2
}
export -f run_one
export SLAMR="$slamr" OUT="$out" NOISE="$noise"
xargs -P "$jobs" -L 1 bash -c 'run_one "$@"' _ < "$runs"
python3 bench/tag_classes.py "$out"
