#!/usr/bin/env bash
# Checks that the C++ lines changed since BASE follow .clang-format; lines nobody touched are left alone, so the
# tree need not be reformatted first. Prints the diff that would fix them and fails (1) when some do not.
#   tests/check_format.sh [BASE] [REPO]
# BASE: a commit (default: SLAMR_FORMAT_BASE, else where this branch left main, else HEAD). The working tree's
# tracked files are compared with it, committed or not. REPO: the checkout (default: this script's).
# Exits 77 (ctest: skipped) when clang-format or git is missing or REPO is not a git checkout.
# CLANG_FORMAT names the binary (default: clang-format).
set -euo pipefail

repo=${2:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
clang_format=${CLANG_FORMAT:-clang-format}

skip() {
  echo "check_format: skipped: $1"
  exit 77
}
command -v "$clang_format" > /dev/null || skip "$clang_format not found (apt-get install clang-format)"
command -v git > /dev/null || skip "git not found"
git -C "$repo" rev-parse --git-dir > /dev/null 2>&1 || skip "$repo is not a git checkout"
command -v git-clang-format > /dev/null || skip "git-clang-format not found (it comes with clang-format)"

base=${1:-${SLAMR_FORMAT_BASE:-}}
if [[ -z $base ]]; then
  base=$(git -C "$repo" merge-base HEAD main 2> /dev/null || git -C "$repo" rev-parse HEAD)
fi
git -C "$repo" rev-parse --verify --quiet "$base^{commit}" > /dev/null || {
  echo "check_format: '$base' is not a commit in $repo"
  exit 2
}

cd "$repo"
out=$(git clang-format --binary "$(command -v "$clang_format")" --extensions h,hpp,cpp --diff "$base" -- 2>&1) || true
case $out in
  "" | "no modified files to format" | "clang-format did not modify any files")
    echo "check_format: the lines changed since $(git rev-parse --short "$base") follow .clang-format"
    ;;
  *)
    echo "$out"
    echo "check_format: lines changed since $(git rev-parse --short "$base") do not follow .clang-format (the diff above" \
      "fixes them: git clang-format $base)"
    exit 1
    ;;
esac
