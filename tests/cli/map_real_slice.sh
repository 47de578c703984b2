#!/usr/bin/env bash
# slamr map on the first 600 s of the Intel log, then slamr eval on the relations inside that slice.
set -euo pipefail
slamr=$1 data=$2 work=$3
if [ ! -f "$data/intel.clf" ] || [ ! -f "$data/intel.relations" ]; then
  echo "SKIP: $data/intel.clf not found (public source: see README, Datasets)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
head -n 6000 "$data/intel.clf" > "$work/slice.clf"
scans=$(grep -c '^FLASER' "$work/slice.clf")

"$slamr" map "$work/slice.clf" -o "$work/out" -q
for f in map.pgm map.yaml map.png trajectory.txt trajectory.tum; do
  [ -s "$work/out/$f" ] || { echo "FAIL: $f missing or empty"; exit 1; }
done
[ "$(head -c 2 "$work/out/map.pgm")" = "P5" ] || { echo "FAIL: map.pgm is not a P5 PGM"; exit 1; }
grep -q '^origin: \[' "$work/out/map.yaml" || { echo "FAIL: map.yaml has no origin"; exit 1; }
grep -q '^image: map.pgm' "$work/out/map.yaml" || { echo "FAIL: map.yaml does not name map.pgm"; exit 1; }
poses=$(grep -vc '^#' "$work/out/trajectory.txt")
[ "$poses" -eq "$scans" ] || { echo "FAIL: $poses poses for $scans scans"; exit 1; }
# The TUM copy: the same poses, eight fields each, and the same timestamps as ours.
tum_bad=$(grep -v '^#' "$work/out/trajectory.tum" | awk 'NF != 8' | wc -l)
[ "$tum_bad" -eq 0 ] || { echo "FAIL: $tum_bad trajectory.tum lines are not t x y z qx qy qz qw"; exit 1; }
cmp -s <(grep -v '^#' "$work/out/trajectory.txt" | awk '{ print $1, $2, $3 }') \
       <(grep -v '^#' "$work/out/trajectory.tum" | awk '{ print $1, $2, $3 }') ||
  { echo "FAIL: trajectory.tum's t x y differ from trajectory.txt's"; exit 1; }

# Relations whose two timestamps both fall in the slice.
last=$(grep '^FLASER' "$work/slice.clf" | tail -1 | awk '{ print $(NF-2) }')
awk -v last="$last" '$1 <= last && $2 <= last' "$data/intel.relations" > "$work/slice.relations"
[ -s "$work/slice.relations" ] || { echo "FAIL: no relations inside the slice"; exit 1; }
"$slamr" eval --relations "$work/slice.relations" "$work/out/trajectory.txt" > "$work/metric.txt"
cat "$work/metric.txt"
used=$(awk '/Relations used/ { print $3 }' "$work/metric.txt")
total=$(wc -l < "$work/slice.relations")
[ "$used" -eq "$total" ] || { echo "FAIL: $used of $total relations matched the trajectory"; exit 1; }
# Raw odometry on this slice is off by decimetres; SLAM must be clearly better than that.
mean=$(awk '/Abs translational error/ { print $4 }' "$work/metric.txt")
awk -v m="$mean" 'BEGIN { exit !(m < 0.10) }' || { echo "FAIL: mean translational error $mean m on the slice"; exit 1; }
echo "PASS: $scans scans mapped, $used relations, mean error $mean m"
