#!/usr/bin/env bash
# slamr refuses bad input with a non-zero exit and a one-line reason, and never crashes.
set -uo pipefail
slamr=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
failures=0

expect_fail() {  # expect_fail DESCRIPTION ARGS...
  local what=$1; shift
  "$slamr" "$@" > "$work/out.txt" 2> "$work/err.txt"
  local rc=$?
  local lines
  lines=$(wc -l < "$work/err.txt")
  if [ "$rc" -eq 0 ] || [ "$rc" -ge 128 ]; then
    echo "FAIL ($what): exit code $rc"; failures=$((failures + 1))
  elif [ "$lines" -ne 1 ]; then
    echo "FAIL ($what): expected one line on stderr, got $lines:"; cat "$work/err.txt"; failures=$((failures + 1))
  else
    echo "ok ($what): $(cat "$work/err.txt")"
  fi
}

head -c 4096 /dev/urandom > "$work/random.bin"
printf 'hello\nthis is not a log\n' > "$work/text.txt"
: > "$work/empty.clf"
expect_fail "no command"
expect_fail "unknown command" frobnicate
expect_fail "missing log" map "$work/nope.clf" -o "$work/o"
expect_fail "binary file" map "$work/random.bin" -o "$work/o"
expect_fail "text file" map "$work/text.txt" -o "$work/o"
expect_fail "empty file" map "$work/empty.clf" -o "$work/o"
expect_fail "no output dir" map "$work/text.txt"
expect_fail "bad number" map "$work/text.txt" -o "$work/o" --resolution fine
expect_fail "unknown option" map "$work/text.txt" -o "$work/o" --resolutoin 0.1
expect_fail "eval without relations" eval "$work/text.txt"
expect_fail "eval on garbage" eval --relations "$work/random.bin" "$work/text.txt"
printf '1.0 2.0 0 0 0 0 0 0\n' > "$work/ok.relations"
printf '# slamr trajectory v9\n1.0 0 0 0\n2.0 0 0 0\n' > "$work/future.txt"
expect_fail "trajectory from a newer version" eval --relations "$work/ok.relations" "$work/future.txt"

# A log whose odometry jumps 2 km halfway (issue 7): mapped, warned about, the map no bigger than without it.
for jump in 0 2000; do
  awk -v jump="$jump" 'BEGIN {
    for (k = 0; k < 12; ++k) {
      x = 0.05 * k; ox = x + (k >= 6 ? jump : 0); line = "FLASER 181";
      for (i = 0; i <= 180; ++i) line = line " 2.000";
      printf "%s %.3f 0 0 %.3f 0 0 %.3f host %.3f\n", line, x, ox, 0.1 * k, 0.1 * k;
    } }' > "$work/jump$jump.clf"
  "$slamr" map "$work/jump$jump.clf" -o "$work/jump$jump" -q 2> "$work/jump$jump.err" ||
    { echo "FAIL: map with an odometry jump of $jump m"; cat "$work/jump$jump.err"; failures=$((failures + 1)); }
done
grep -q "odometry jumps 2000.0 m" "$work/jump2000.err" || { echo "FAIL: no odometry jump warning"; cat "$work/jump2000.err"; failures=$((failures + 1)); }
cmp -s <(head -n 3 "$work/jump0/map.pgm") <(head -n 3 "$work/jump2000/map.pgm") ||  # P5, comment, width height
  { echo "FAIL: the odometry jump changed the map size"; failures=$((failures + 1)); }

# On a log that maps (above), every option is range-checked (issue 19): an int overflowed in the grid blend, a zero range mapped nothing.
expect_fail "quality overflow" map "$work/jump0.clf" -o "$work/o" --quality 1000000000
expect_fail "zero max range" map "$work/jump0.clf" -o "$work/o" --max-range 0
expect_fail "fractional integer" map "$work/jump0.clf" -o "$work/o" --search-failures 2.5
expect_fail "fractional seed" map "$work/jump0.clf" -o "$work/o" --seed 1.5
expect_fail "negative range-max" map "$work/jump0.clf" -o "$work/o" --range-max -3
expect_fail "zero sim speed" sim --world semi_rectangular --speed 0
expect_fail "huge rfid range" sim --world semi_rectangular --rfid-range 1e9
expect_fail "zero record time scale" record --laser /dev/null -o "$work/r.clf" --time-scale 0
"$slamr" map "$work/jump0.clf" -o "$work/o" --quality 1000000000 2> "$work/quality.err"
grep -q "between 1 and 256, got 1000000000" "$work/quality.err" ||
  { echo "FAIL: the range message does not give the range"; failures=$((failures + 1)); }
# `--` ends the options: a log whose name starts with '-' is read as the log, not refused as an option.
(cd "$work" && "$slamr" map -o o -q -- -missing.clf 2> dash.err)
grep -q -- "-missing.clf" "$work/dash.err" && ! grep -q "unknown option" "$work/dash.err" ||
  { echo "FAIL: -- did not end the options:"; cat "$work/dash.err"; failures=$((failures + 1)); }
"$slamr" --help | grep -q "usage: slamr" || { echo "FAIL: --help"; failures=$((failures + 1)); }
"$slamr" --version | grep -Eq "^slamr [0-9]+\.[0-9]+" || { echo "FAIL: --version"; failures=$((failures + 1)); }
# Read the whole help (grep -q would stop early and, under pipefail, fail on slamr's SIGPIPE: the help is long).
"$slamr" map --help | grep -- "--resolution" > /dev/null || { echo "FAIL: map --help lists options"; failures=$((failures + 1)); }
[ "$failures" -eq 0 ] && echo "PASS" || exit 1
