#!/usr/bin/env bash
# tests/check_format.sh must fail on a badly formatted changed line and pass when only untouched lines are off
# style, or it proves nothing. Works in a throw-away git repository with this checkout's .clang-format.
#   tests/check_format_test.sh WORK_DIR
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=${1:?usage: check_format_test.sh WORK_DIR}
clang_format=${CLANG_FORMAT:-clang-format}
command -v "$clang_format" > /dev/null || { echo "check_format_test: skipped: $clang_format not found"; exit 77; }
command -v git-clang-format > /dev/null || { echo "check_format_test: skipped: git-clang-format not found"; exit 77; }

repo="$work/format_repo"
rm -rf "$repo"
mkdir -p "$repo"
cp "$here/../.clang-format" "$repo/"
git -C "$repo" init -q
git -C "$repo" config user.email check@example.invalid
git -C "$repo" config user.name check
# An old line already off style: nobody touches it, so it must never count.
printf 'int old_style(  int a ){return a;}\n\nint f(int a) { return a; }\n' > "$repo/a.cpp"
git -C "$repo" add -A
git -C "$repo" commit -qm base
base=$(git -C "$repo" rev-parse HEAD)

expect() {  # expect RC DESCRIPTION
  local rc=0
  bash "$here/check_format.sh" "$base" "$repo" > "$work/format_out.txt" 2>&1 || rc=$?
  if [[ $rc -ne $1 ]]; then
    echo "check_format_test: $2: exit $rc, expected $1"
    cat "$work/format_out.txt"
    exit 1
  fi
}

expect 0 "no change"
printf 'int old_style(  int a ){return a;}\n\nint f(int a) { return a; }\nint g(int b) { return b; }\n' > "$repo/a.cpp"
expect 0 "a well-formatted new line beside an untouched off-style one"
printf 'int old_style(  int a ){return a;}\n\nint f(int a) { return a; }\nint g( int b ){return b;}\n' > "$repo/a.cpp"
expect 1 "an off-style new line"
git -C "$repo" commit -qam "committed, still off style"
expect 1 "an off-style line committed after the base"
echo "check_format_test: changed lines are checked, untouched ones are not"
