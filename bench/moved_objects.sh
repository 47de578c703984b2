#!/usr/bin/env bash
# Moved objects (issue 18): for each generated world (seed N of kind K, N in 1..SEEDS; never 1001-1020, the
# reporting split), 1-3 tagged objects (1 + (N-1) mod 3) are carried 0.5-2 m (core/sim/next_day.h, seed N) and the
# world is driven PASSES laps more, twice: with the move during the run (at the end of the first lap) and between
# two sessions (the second continues the first's map from the known start, on the next day's world: the moves,
# one object gone, one new). Each is scored on the simulator's truth against the same drive with nothing moved
# (build/bench/moved_objects_trials, app/slamr/moved_objects_trial.h): moves detected, static tags taken for moved,
# the worst relocated centre's distance from its object's new centre (through the run's ATE alignment), the worst
# move's "from" point (the tag history's) from its object's old centre, ATE with
# and without the moves, and after which pass each old footprint reads free in the map (app/slamr/old_footprint.h).
# OUT/table.md holds the table for BENCHMARKS.md section 12.
#
#   bash bench/moved_objects.sh BUILD_DIR OUT_DIR [SEEDS] [KINDS] [JOBS] [PASSES]
#     SEEDS   seeds 1..SEEDS per kind (default 10)
#     KINDS   generated kinds (default "mixed")
#     JOBS    runs at once (default 2; the machine's cores are shared, keep it at 2 or less)
#     PASSES  laps after the move (default 3: issue 18's "gone after at most three passes")
# Runs already in OUT_DIR are kept, so an interrupted run resumes; delete OUT_DIR to start afresh.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { echo "usage: bash bench/moved_objects.sh BUILD_DIR OUT_DIR [SEEDS] [KINDS] [JOBS] [PASSES]" >&2; exit 2; }
build=$1
out=$2
seeds=${3:-10}
kinds=${4:-mixed}
jobs=${5:-2}
passes=${6:-3}
trials="$build/bench/moved_objects_trials"
[ -x "$trials" ] || { echo "no $trials: build first (ninja -C $build moved_objects_trials)" >&2; exit 1; }
[ "$jobs" -le 2 ] || { echo "JOBS must be 1 or 2 (shared cores)" >&2; exit 1; }
[ "$seeds" -le 1000 ] || { echo "SEEDS above 1000 would reach the reporting split (1001-1020)" >&2; exit 1; }
mkdir -p "$out/runs"

# 1. The runs, one line each: KIND SEED MOVED WHEN.
list="$out/runs.list"
: > "$list"
for kind in $kinds; do
  for s in $(seq 1 "$seeds"); do
    for when in during between; do echo "$kind $s $(( 1 + (s - 1) % 3 )) $when" >> "$list"; done
  done
done

run_one() {  # KIND SEED MOVED WHEN
  local file="$out/runs/$1_$2_$4.txt"
  [ -s "$file" ] && grep -q '^summary' "$file" && return 0
  local start=$SECONDS
  "$trials" --seed "$2" --kind "$1" --moved "$3" --when "$4" --passes "$passes" > "$file.tmp" 2> "$out/runs/$1_$2_$4.err" &&
    echo "wall_s $(( SECONDS - start ))" >> "$file.tmp" && mv "$file.tmp" "$file" ||
    echo "error: $1 $2 $4: $(cat "$out/runs/$1_$2_$4.err")"
}
export -f run_one
export out trials passes
echo "$(wc -l < "$list") runs, $jobs at once" >&2
xargs -P "$jobs" -L 1 bash -c 'run_one "$@"' _ < "$list"

# 2. The table: one row per run, then the totals per case. Summary fields are read by name.
{
  echo "| world | moved | when | moves detected | static taken for moved | worst relocated centre | worst \"from\" point | worst static centre (nothing moved) | ATE moved / none | old footprints gone within $passes passes (worst pass) | wall |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  for f in "$out"/runs/*.txt; do
    awk '$1 == "wall_s" { wall = $2 }
      $1 == "summary" { for (i = 2; i < NF; i += 2) v[$i] = $(i + 1) }
      END {
        worst = v["worst_passes"] == 99 ? "not all" : "pass " v["worst_passes"]
        printf "| %s | %d | %s | %d of %d | %d of %d | %.3f m | %.3f m | %.3f m | %.4f / %.4f m (%+.0f %%) | %d of %d (%s) | %d s |\n",
          v["world"], v["moved"], v["when"], v["detected"], v["moved"], v["static_moved"], v["static_read"],
          v["max_centre_error_m"], v["max_from_error_m"], v["still_centre_error_max_m"], v["ate_moved_m"], v["ate_still_m"],
          (v["ate_still_m"] > 0 ? 100 * (v["ate_moved_m"] / v["ate_still_m"] - 1) : 0),
          v["cleared"], v["footprints"], worst, wall }' "$f"
  done
  echo
  echo "| case | runs | moves detected | static taken for moved | relocated centres within 50 mm | worst relocated centre | \"from\" points within 50 mm | worst \"from\" point | runs with ATE within 10 % | old footprints gone within $passes passes |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  for when in during between all; do
    awk -v when="$when" '$1 == "tag" && (when == "all" || FILENAME ~ "_" when ".txt$") {
        tags++; if ($10 >= 0 && $10 <= 0.050) near++; if ($12 >= 0 && $12 <= 0.050) from_near++ }
      $1 == "summary" && (when == "all" || $5 == when) {
        for (i = 2; i < NF; i += 2) v[$i] = $(i + 1)
        runs++; moved += v["moved"]; det += v["detected"]; smoved += v["static_moved"]; sread += v["static_read"]
        if (v["max_centre_error_m"] > worst) worst = v["max_centre_error_m"]
        if (v["max_from_error_m"] > worst_from) worst_from = v["max_from_error_m"]
        if (v["ate_moved_m"] <= 1.10 * v["ate_still_m"]) ate_ok++
        fp += v["footprints"]; gone += v["cleared"] }
      END { printf "| %s | %d | %d of %d | %d of %d | %d of %d | %.3f m | %d of %d | %.3f m | %d of %d | %d of %d |\n",
        when, runs, det, moved, smoved, sread, near, tags, worst, from_near, tags, worst_from, ate_ok, runs, gone, fp }' "$out"/runs/*.txt
  done
} > "$out/table.md"
cat "$out/table.md"
