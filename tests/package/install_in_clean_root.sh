#!/usr/bin/env bash
# install_in_clean_root.sh BUILD_DIR WORK_DIR VERSION
# The Debian package installs on a clean bookworm root and runs from the installed paths: makes the .deb with
# cpack, a minimal root with mmdebstrap (apt variant), installs the .deb there with apt (which pulls in its Depends,
# so a missing one fails here), then runs `slamr --version`, `slamr-workstation --version` and the workstation on
# the simulator under xvfb for a few seconds. Skipped (exit 77) when mmdebstrap is not installed: this test never
# downloads a root unless the machine has the tool. Needs root (or a user namespace) and the Debian mirror.
set -euo pipefail
build=$1 work=$2 version=$3

if ! command -v mmdebstrap > /dev/null; then
  echo "SKIP: mmdebstrap is not installed (Debian package mmdebstrap); the clean-root install is not checked"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" > cpack.log) || { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/slamr-workstation_"$version"_*.deb)
echo "package: $deb"
dpkg-deb --field "$deb" Depends

# Each hook runs inside the new root; a failing one fails mmdebstrap. The root is thrown away (tar to /dev/null).
# The workstation runs on the simulator for 8 s: timeout's 124 is success, a crash or a missing library is not.
run_gui='out=$(xvfb-run -a timeout 8 slamr-workstation --simulate square_8_objects 2>&1); rc=$?;
         echo "$out" | tail -5; [ "$rc" -eq 124 ] && ! echo "$out" | grep -q "Could not load the Qt platform plugin"'
set +e
mmdebstrap --variant=apt --include=xvfb,xauth \
  --customize-hook="copy-in $deb /tmp" \
  --customize-hook="chroot \"\$1\" sh -c 'DEBIAN_FRONTEND=noninteractive apt-get install -y -q /tmp/$(basename "$deb")'" \
  --customize-hook='chroot "$1" sh -c "command -v slamr slamr-workstation && slamr --version"' \
  --customize-hook='chroot "$1" sh -c "env -u DISPLAY slamr-workstation --version"' \
  --customize-hook='chroot "$1" sh -c "ls /usr/share/applications/org.slamr.workstation.desktop /usr/lib/udev/rules.d/60-slamr-devices.rules /usr/share/man/man1/slamr.1*"' \
  --customize-hook="chroot \"\$1\" bash -c '$run_gui'" \
  bookworm /dev/null > "$work/mmdebstrap.log" 2>&1
status=$?
grep -v '^I: ' "$work/mmdebstrap.log" | grep -v -E '^(Get|Selecting|Preparing|Unpacking|Setting up|Processing)' | tail -40
[ "$status" -eq 0 ] && echo "ok: installed and ran in a clean bookworm root" || echo "FAIL: mmdebstrap exited $status"
exit "$status"
