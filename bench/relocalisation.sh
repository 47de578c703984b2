#!/usr/bin/env bash
# Relocalisation from random starts (issue 18, part 4). For each world (the shipped ones, and generated ones
# `slamr world generate --seed N --kind K` for N in 1..SEEDS; never 1001-1020, the reporting split): the world is
# mapped once along its drive (the saved session), then STARTS random poses inside the saved map's free area
# (clear of everything by 0.45 m, enclosed by walls, on a cell the map saw as free); from each the robot drives
# (app/slamr/relocalisation_drive.h: turns to the longest free way its laser sees, goes straight at 0.3 m/s, stops
# 0.45 m short, turns again) and the Relocaliser (core/slam/relocaliser.h) is fed what it sees and reads. It succeeds when it accepts
# within 10 s of data. The rule for a wrong localisation: the start pose it reports is further than 0.3 m or
# 10 degrees from where the saved map has the simulator's true start (the start seen from the mapping run's nearest
# true pose, put on that pose as the saved session estimated it: the map's own drift is not the localisation's). bench/out/relocalisation/table.md holds
# the table for BENCHMARKS.md section 12.
#
#   bash bench/relocalisation.sh [BUILD_DIR] [OUT_DIR] [JOBS] [SEEDS] [STARTS] [KINDS] [PASSES]
#     JOBS    worlds at once (default 2; the machine's cores are shared, keep it at 2 or less)
#     SEEDS   generated worlds per kind, seeds 1..SEEDS (default 10; 0 = shipped only)
#     STARTS  random starts per world (default 20)
#     KINDS   generated kinds (default "mixed": a kind per seed, with symmetric rooms; e.g. "room lshape")
#     PASSES  "random" (default: STARTS random starts, the exploring drive) or "tags" (instead one drive past each
#             tag the saved session knows: the read is the prior; STARTS is then unused)
# Worlds already in OUT_DIR are kept, so an interrupted run resumes; delete OUT_DIR to start afresh.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-bench/out/relocalisation}
jobs=${3:-2}
seeds=${4:-10}
starts=${5:-20}
kinds=${6:-mixed}
passes=${7:-random}
case "$passes" in random) tag_flag=0 ;; tags) tag_flag=1 ;; *) echo "PASSES must be random or tags" >&2; exit 1 ;; esac
slamr="$build/app/slamr/slamr"
trials="$build/bench/relocalisation_trials"
for b in "$slamr" "$trials"; do
  [ -x "$b" ] || { echo "no $b: build first (ninja -C $build slamr relocalisation_trials)" >&2; exit 1; }
done
[ "$jobs" -le 2 ] || { echo "JOBS must be 1 or 2 (shared cores)" >&2; exit 1; }
[ "$seeds" -le 1000 ] || { echo "SEEDS above 1000 would reach the reporting split (1001-1020)" >&2; exit 1; }
mkdir -p "$out/worlds" "$out/runs"

# 1. The worlds, one line each: NAME WORLD DRIVE.
worlds="$out/worlds.list"
: > "$worlds"
for f in resources/worlds/*.world; do
  n=$(basename "$f" .world)
  echo "$n $n $n" >> "$worlds"
done
for kind in $kinds; do
  for s in $(seq 1 "$seeds"); do
    "$slamr" world generate --seed "$s" --kind "$kind" -o "$out/worlds" > "$out/worlds/${kind}_$s.check"
    # Only the two-word "world FILE" / "drive FILE" lines: the check also prints "drive finishes: yes".
    w=$(awk '$1 == "world" && NF == 2 { print $2 }' "$out/worlds/${kind}_$s.check")
    d=$(awk '$1 == "drive" && NF == 2 { print $2 }' "$out/worlds/${kind}_$s.check")
    echo "$(basename "$w" .world) $w $d" >> "$worlds"
  done
done

# 2. The trials, a world per process.
run_one() {  # NAME WORLD DRIVE
  local file="$out/runs/$1.txt"
  [ -s "$file" ] && grep -q '^summary' "$file" && return 0
  "$trials" --world "$2" --drive "$3" --starts "$starts" --seed 1 --tag-passes "$tag_flag" > "$file.tmp" 2> "$out/runs/$1.err" &&
    mv "$file.tmp" "$file" || echo "error: $1: $(cat "$out/runs/$1.err")"
}
export -f run_one
export out trials starts tag_flag
echo "$(wc -l < "$worlds") worlds x $starts starts, $jobs at once" >&2
xargs -P "$jobs" -L 1 bash -c 'run_one "$@"' _ < "$worlds"

# 3. The table: one row per world, then the total.
{
  echo "| world | starts | localised within 10 s | wrong | mean time to localise | worst right error | wall per start |"
  echo "| --- | --- | --- | --- | --- | --- | --- |"
  # Fields counted from the end: the world's display name may hold spaces; the row is named by its file.
  awk '$1 == "summary" { n = FILENAME; sub(/.*\//, "", n); sub(/\.txt$/, "", n)
      printf "| %s | %d | %d (%.0f %%) | %d | %.1f s | %.3f m, %.1f deg | %.1f s |\n", n, $(NF-12), $(NF-10),
        $(NF-12) ? 100 * $(NF-10) / $(NF-12) : 0, $(NF-8), $(NF-6), $(NF-4), $(NF-2), $NF
      t += $(NF-12); ok += $(NF-10); bad += $(NF-8) }
    END { printf "| **all** | %d | %d (%.1f %%) | %d | | | |\n", t, ok, t ? 100 * ok / t : 0, bad }' "$out"/runs/*.txt
} > "$out/table.md"
cat "$out/table.md"
