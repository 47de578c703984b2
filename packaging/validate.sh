#!/usr/bin/env bash
# validate.sh TOOL FILE...: checks desktop files, AppStream metainfo and man pages with their own validators.
# Exit 77 (ctest's skip) with a message when the validator is not installed.
set -uo pipefail
tool=$1; shift
if ! command -v "$tool" > /dev/null; then
  echo "SKIP: $tool is not installed (Debian: desktop-file-utils, appstream, groff-base)"
  exit 77
fi
case "$tool" in
  desktop-file-validate) out=$(desktop-file-validate "$@" 2>&1) ;;
  appstreamcli) out=$(appstreamcli validate --no-net --explain "$@" 2>&1) ;;
  # groff prints a warning for every roff mistake; -z discards the output, -ww enables all warnings.
  groff) out=$(for f in "$@"; do groff -man -Tutf8 -ww -z "$f" 2>&1; done) ;;
  *) echo "validate.sh: unknown tool $tool"; exit 2 ;;
esac
rc=$?
echo "$out"
# desktop-file-validate and groff report some problems as warnings with exit 0: any output is a failure.
if [ "$rc" -ne 0 ] || { [ "$tool" != appstreamcli ] && [ -n "$out" ]; }; then
  echo "FAIL: $tool on $*"
  exit 1
fi
echo "ok: $tool on $*"
