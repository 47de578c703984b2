#!/usr/bin/env bash
# slamr navigate over every tag of every shipped world and of generated worlds, plus explore from each world's
# start (issue 17). Each run is scored by the simulator on the true world (result.txt: reached or failed and why,
# time, true path, least clearance, contacts, the shortest collision-free path, the goal error, explore coverage);
# bench/navigation_table.py turns the runs into the markdown table of BENCHMARKS.md.
#
#   bash bench/navigation.sh [BUILD_DIR] [OUT_DIR] [JOBS] [SEEDS] [NOISE] [GOALS]
#     JOBS    runs at once (default 2; the machine's cores are shared, keep it at 2 or less)
#     SEEDS   generated worlds `slamr world generate --seed N` for N in 1..SEEDS (default 10; 0 = shipped only)
#     NOISE   the simulator's noise profile: ideal (default) or realistic
#     GOALS   all (default), tags or explore
# Runs already in OUT_DIR are kept, so an interrupted run resumes; delete OUT_DIR to start afresh.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-bench/out/navigation}
jobs=${3:-2}
seeds=${4:-10}
noise=${5:-ideal}
goals=${6:-all}
slamr="$build/app/slamr/slamr"
[ -x "$slamr" ] || { echo "no $slamr: build first (ninja -C $build slamr)" >&2; exit 1; }
[ "$jobs" -le 2 ] || { echo "JOBS must be 1 or 2 (shared cores)" >&2; exit 1; }
out="$out/$noise"
mkdir -p "$out/worlds" "$out/runs"

# 1. The worlds: the shipped ones by name (their files list the tags), the generated ones as files.
worlds="$out/worlds.list"
: > "$worlds"
for f in resources/worlds/*.world; do echo "$(basename "$f" .world) $f" >> "$worlds"; done
for s in $(seq 1 "$seeds"); do
  "$slamr" world generate --seed "$s" -o "$out/worlds" > "$out/worlds/seed_$s.check"
  f=$(sed -n 's/^world //p' "$out/worlds/seed_$s.check")
  echo "$f $f" >> "$worlds"
done

# 2. The runs: every tag (by its ID, which is never empty), and explore. One line: NAME WORLD GOAL.
runs="$out/runs.list"
: > "$runs"
while read -r world file; do
  name=$(basename "$world" .world)
  if [ "$goals" != explore ]; then
    for id in $(awk '$1 == "tag" { print $2 }' "$file"); do echo "${name}__$id $world $id" >> "$runs"; done
  fi
  [ "$goals" = tags ] || echo "${name}__explore $world explore" >> "$runs"
done < "$worlds"

run_one() {  # NAME WORLD GOAL
  local dir="$out/runs/$1"
  [ -s "$dir/result.txt" ] && return 0
  "$slamr" navigate --world "$2" --to "$3" --noise "$noise" -q -o "$dir.tmp" > /dev/null 2> "$dir.err" || true
  if [ -s "$dir.tmp/result.txt" ]; then rm -rf "$dir" && mv "$dir.tmp" "$dir"; else echo "error: $1: $(cat "$dir.err")"; fi
}
export -f run_one
export out slamr noise
echo "$(wc -l < "$runs") runs, $jobs at once" >&2
xargs -P "$jobs" -L 1 bash -c 'run_one "$@"' _ < "$runs"

# 3. The table.
python3 bench/navigation_table.py "$out" > "$out/table.md"
cat "$out/table.md"
