#!/usr/bin/env bash
# slamr navigate --ptys (issue 17): the same goal through the simulator's pseudo-terminals, the real drivers and the
# SLAM worker ends with a result line (reached, or failed with a reason: never a hang or an error) and its outputs.
# Scores are not asserted here: the live path's latency is measured by bench/navigation.sh's pty runs.
set -uo pipefail
slamr=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

timeout 300 "$slamr" navigate --world square_8_objects --to 3 --ptys --time-scale 3 -q -o "$work/tag3" \
  > "$work/out.txt" 2> "$work/err.txt"
rc=$?
[ "$rc" -eq 0 ] || [ "$rc" -eq 3 ] || fail "exit code $rc: $(cat "$work/err.txt")"
line=$(grep '^result ' "$work/tag3/result.txt" 2>/dev/null)
echo "tag 3 over the ptys: $line"
[[ "$line" =~ ^result\ (reached|failed\ .+)\ time_s\ [0-9.]+\ path_m\ [0-9.]+\ min_clearance_m\ -?[0-9.]+\ contacts\ [0-9]+ ]] ||
  fail "no result line: '$line'"
for f in trajectory.txt ground_truth.txt map.pgm map.yaml map.png; do
  [ -s "$work/tag3/$f" ] || fail "no $f"
done
[ "$(grep -vc '^#' "$work/tag3/trajectory.txt")" -gt 100 ] || fail "a short trajectory"
exit $((failures > 0))
