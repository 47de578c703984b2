#!/usr/bin/env bash
# no_display_test.sh WORKSTATION VERSION: --help and --version answer without a display (no DISPLAY, no
# WAYLAND_DISPLAY, no QT_QPA_PLATFORM), as on a server or in a package check, instead of aborting (exit 134).
set -uo pipefail
app=$1 version=$2
failures=0
check() {  # check OPTION EXPECTED_TEXT
  local out rc
  out=$(env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$app" "$1" 2>&1)
  rc=$?
  if [ "$rc" -ne 0 ]; then
    echo "FAIL: $1 exited $rc: $out"; failures=$((failures + 1))
  elif ! grep -qF -- "$2" <<< "$out"; then
    echo "FAIL: $1 did not print '$2': $out"; failures=$((failures + 1))
  else
    echo "ok: $1"
  fi
}
check --version "slamr-workstation $version"
check -v "slamr-workstation $version"
check --help "--simulate"
check -h "--tags"
exit $failures
