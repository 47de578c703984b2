#!/usr/bin/env bash
# ThreadSanitizer run of the worker/GUI and device tests (issue 7), in one command:
#   tests/tsan_run.sh            build the tsan preset (build-tsan/) for these tests and run each
#   tests/tsan_run.sh --no-build run what is already built
# Every process writes its reports (children such as `slamr sim` too) to
# build-tsan/tsan-logs/<test>.tsan.<pid>; the table counts them. Exit status 0 only if every test
# passed and no process reported anything. docs/hardening.md explains the shim and the suppressions.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-tsan
logs=$build/tsan-logs

# Test binary and the QtTest functions / gtest filter to run (empty: all of them).
# devices_sim_test runs whole: about 10 minutes under TSan for its recordings at their former 2x clock
# (docs/hardening.md; they now run at 5x).
tests=(
  "tsan_qt_shim_test|"
  "session_test|"
  "slam_worker_test|"
  "log_replay_test|"
  "main_window_test|"
  "session_controller_test|"
  "device_controller_test|"
  "devices_test|"
  "sim_emulators_test|"
  "devices_sim_test|"
)
declare -A binary_dir=(
  [tsan_qt_shim_test]=tests [session_test]=core/io/session [slam_worker_test]=core/runtime
  [log_replay_test]=core/runtime [main_window_test]=app/workstation [session_controller_test]=app/workstation
  [device_controller_test]=app/workstation [devices_test]=core/devices [sim_emulators_test]=core/sim/emulators
  [devices_sim_test]=.
)

if [[ ${1:-} != --no-build ]]; then
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  (cd "$root" && cmake --preset tsan "${launcher[@]}") >/dev/null || exit 1
  nice -n 10 ninja -C "$build" tsan_qt_shim_test tsan_qt_shim_control_test slamr session_record_helper \
    "${!binary_dir[@]}" || exit 1
fi

mkdir -p "$logs"
rm -f "$logs"/*.tsan.* "$logs"/*.out
export QT_QPA_PLATFORM=offscreen
# die_after_fork=0: QProcess forks and execs from a multi-threaded process (the child only execs).
# exitcode=0: a report must not change a test's own result (reports are counted from the logs).
base_options="halt_on_error=0 exitcode=0 die_after_fork=0 second_deadlock_stack=1"
[[ -f $root/tests/tsan.supp ]] && base_options+=" suppressions=$root/tests/tsan.supp"

status=0
printf '%-26s %-6s %-8s %s\n' test result reports seconds
for entry in "${tests[@]}"; do
  name=${entry%%|*}
  args=${entry#*|}
  bin=$build/${binary_dir[$name]}/$name
  start=$(date +%s)
  # shellcheck disable=SC2086  # the function names are separate arguments
  TSAN_OPTIONS="$base_options log_path=$logs/$name.tsan" QTEST_FUNCTION_TIMEOUT=1800000 \
    "$bin" $args >"$logs/$name.out" 2>&1
  rc=$?
  seconds=$(($(date +%s) - start))
  reports=$(cat "$logs/$name".tsan.* 2>/dev/null | grep -c '^WARNING: ThreadSanitizer' || true)
  result=pass
  ((rc != 0)) && result="rc=$rc"
  ((rc != 0 || reports != 0)) && status=1
  printf '%-26s %-6s %-8s %s\n' "$name" "$result" "$reports" "$seconds"
done
exit $status
