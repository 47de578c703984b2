#!/usr/bin/env bash
# slamr navigate (issue 17): a tag of a small shipped world is reached with no contact, the outputs are written,
# and an unknown tag or world is refused with one line naming it and a non-zero exit, before anything runs.
set -uo pipefail
slamr=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# Tag 3 of the square room, after the world's own mapping lap, in-process.
"$slamr" navigate --world square_8_objects --to 3 -o "$work/tag3" -q > "$work/tag3.out" 2> "$work/tag3.err"
rc=$?
[ "$rc" -eq 0 ] || fail "tag 3: exit code $rc: $(cat "$work/tag3.err")"
line=$(grep '^result ' "$work/tag3/result.txt" 2>/dev/null)
echo "tag 3: $line"
[[ "$line" == "result reached "* ]] || fail "tag 3 not reached: $line"
[[ "$line" == *" contacts 0"* ]] || fail "tag 3: contacts: $line"
head -1 "$work/tag3/result.txt" | grep -q '^# slamr navigate result v1$' || fail "result.txt has no version line"
grep -q "^$line\$" "$work/tag3.out" || fail "the result line is not printed"
error=$(sed -n 's/.* goal_error_m \([0-9.]*\).*/\1/p' <<< "$line")
awk -v e="$error" 'BEGIN { exit !(e != "" && e < 0.15) }' || fail "tag 3: goal error '$error' m, not below 0.15"
for f in trajectory.txt ground_truth.txt map.pgm map.yaml map.png tags.csv; do
  [ -s "$work/tag3/$f" ] || fail "tag 3: no $f"
done

expect_refused() {  # expect_refused DESCRIPTION PATTERN ARGS...
  local what=$1 pattern=$2; shift 2
  "$slamr" navigate "$@" > "$work/out.txt" 2> "$work/err.txt"
  local rc=$?
  if [ "$rc" -eq 0 ] || [ "$rc" -ge 128 ]; then fail "$what: exit code $rc"; return; fi
  if [ "$(wc -l < "$work/err.txt")" -ne 1 ] || ! grep -q -- "$pattern" "$work/err.txt"; then
    fail "$what: expected one line matching '$pattern', got:"; cat "$work/err.txt"; return
  fi
  echo "ok ($what): $(cat "$work/err.txt")"
}
expect_refused "unknown tag" "no tag 'planta' in world square_8_objects (its tags: 1, 2, 3" \
  --world square_8_objects --to planta -o "$work/unknown_tag"
[ -e "$work/unknown_tag/result.txt" ] && fail "unknown tag: a result was written"
expect_refused "unknown world" "no shipped world named 'atlantis'" --world atlantis --to 1 -o "$work/unknown_world"
expect_refused "no goal" "needs --world, --to and -o DIR" --world square_8_objects -o "$work/no_goal"

exit $((failures > 0))
