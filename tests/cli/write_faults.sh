#!/usr/bin/env bash
# Issue 7: `slamr map` writing its outputs to a full disk or into a read-only folder. Expected: a non-zero
# exit (not a signal), a message naming the file and the OS error, and the previous outputs byte-identical,
# with no temporary file left. Full disk: `ulimit -f` with SIGXFSZ ignored (an ignored signal stays ignored
# across exec), so writes fail with EFBIG. Read-only: chmod 0555 when not root; as root (chmod does not stop
# root) a read-only bind mount in a private mount namespace (`unshare -m`); if neither is possible that one
# case is skipped with a message, the full-disk case covers the same error path.
set -uo pipefail
slamr=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

make_log() {  # make_log RANGE FILE: 60 scans down a corridor, every beam at RANGE
  awk -v r="$1" 'BEGIN {
    for (k = 0; k < 60; ++k) {
      x = 0.05 * k; line = "FLASER 181";
      for (i = 0; i <= 180; ++i) line = line " " r;
      printf "%s %.3f 0 0 %.3f 0 0 %.3f host %.3f\n", line, x, x, 0.1 * k, 0.1 * k;
    } }' > "$2"
}
make_log 2.000 "$work/a.clf"
make_log 1.500 "$work/b.clf"
out=$work/out
"$slamr" map "$work/a.clf" -o "$out" -q || { echo "FAIL: the first map"; exit 1; }
cp -a "$out" "$work/before"

# check CASE RC ERRFILE OSERROR: the run failed cleanly, said why and where, and changed nothing.
check() {
  local what=$1 rc=$2 err=$3 os_error=$4
  if [ "$rc" -eq 0 ] || [ "$rc" -ge 128 ]; then fail "$what: exit code $rc (expected an error, not success or a signal)"; fi
  grep -q "$out/map.pgm" "$err" || fail "$what: the message does not name the file: $(cat "$err")"
  grep -q "$os_error" "$err" || fail "$what: the message does not give the OS error '$os_error': $(cat "$err")"
  diff -r "$work/before" "$out" > /dev/null || fail "$what: the previous outputs changed or a temporary was left"
  echo "ok ($what): $(cat "$err")"
}

# Full disk.
( trap '' XFSZ; ulimit -f 2; exec "$slamr" map "$work/b.clf" -o "$out" -q ) 2> "$work/full.err"
check "full disk" $? "$work/full.err" "File too large"

# Read-only folder.
if [ "$(id -u)" -ne 0 ]; then
  chmod 0555 "$out"
  "$slamr" map "$work/b.clf" -o "$out" -q 2> "$work/ro.err"
  rc=$?
  chmod 0755 "$out"
  check "read-only folder" $rc "$work/ro.err" "Permission denied"
elif unshare -m true 2> /dev/null; then
  unshare -m bash -c 'mount --make-rprivate / && mount --bind "$1" "$1" && mount -o remount,bind,ro "$1" &&
                      exec "$2" map "$3" -o "$1" -q' _ "$out" "$slamr" "$work/b.clf" 2> "$work/ro.err"
  check "read-only folder (bind mount)" $? "$work/ro.err" "Read-only file system"
else
  echo "SKIP (read-only folder): running as root without a mount namespace (unshare -m fails), where chmod"
  echo "     does not deny writes; the full-disk case above tests the same error path"
fi

# With room again the same command works and replaces the outputs.
"$slamr" map "$work/b.clf" -o "$out" -q || fail "mapping after the faults"
cmp -s "$work/before/map.pgm" "$out/map.pgm" && fail "the map after the faults is still the old one"
[ "$failures" -eq 0 ] && echo "PASS" || exit 1
