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
# devices_sim_test runs whole, in two processes (below): 307 s under TSan in one, its recordings at 5x.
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
  [devices_sim_test]=tests
)

if [[ ${1:-} != --no-build ]]; then
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  (cd "$root" && cmake --preset tsan "${launcher[@]}") >/dev/null || exit 1
  nice -n 10 ninja -C "$build" tsan_qt_shim_test tsan_qt_shim_control_test slamr session_record_helper \
    "${!binary_dir[@]}" || exit 1
fi

mkdir -p "$logs"
rm -f "$logs"/*.tsan.* "$logs"/*.out "$logs"/*.row
export QT_QPA_PLATFORM=offscreen
# die_after_fork=0: QProcess forks and execs from a multi-threaded process (the child only execs).
# exitcode=0: a report must not change a test's own result (reports are counted from the logs).
base_options="halt_on_error=0 exitcode=0 die_after_fork=0 second_deadlock_stack=1"
[[ -f $root/tests/tsan.supp ]] && base_options+=" suppressions=$root/tests/tsan.supp"

# One binary, or some of its cases, under TSan: prints its row; fails if the test failed or anything was reported.
run_one() {
  local label=$1 name=$2
  shift 2
  local bin=$build/${binary_dir[$name]}/$name start rc seconds reports result=pass
  start=$(date +%s)
  TSAN_OPTIONS="$base_options log_path=$logs/$label.tsan" QTEST_FUNCTION_TIMEOUT=1800000 \
    "$bin" "$@" >"$logs/$label.out" 2>&1
  rc=$?
  seconds=$(($(date +%s) - start))
  reports=$(cat "$logs/$label".tsan.* 2>/dev/null | grep -c '^WARNING: ThreadSanitizer' || true)
  ((rc != 0)) && result="rc=$rc"
  printf '%-40s %-6s %-8s %s\n' "$label" "$result" "$reports" "$seconds"
  ((rc == 0 && reports == 0))
}

# Every function:tag of a QtTest binary but one (its own list, so a new case is never left out).
cases_but() {
  "$build/${binary_dir[$1]}/$1" -datatags | awk -v skip="$2" '{c = NF == 3 ? $2 ":" $3 : $2; if (c != skip) print c}'
}

# The longest case (a 400 s office lap at 5x, half of the whole run) goes beside the others instead of after
# them: the machine has two cores and the rest is one process at a time.
beside_name=devices_sim_test
beside_case=recordThenMapMatchesGroundTruth:office_loop
run_one "$beside_name.office_loop" "$beside_name" "$beside_case" >"$logs/beside.row" &
beside_pid=$!

status=0
printf '%-40s %-6s %-8s %s\n' test result reports seconds
for entry in "${tests[@]}"; do
  name=${entry%%|*}
  args=${entry#*|}
  if [[ $name == "$beside_name" ]]; then
    mapfile -t cases < <(cases_but "$name" "$beside_case")
    run_one "$name" "$name" "${cases[@]}" || status=1
  else
    # shellcheck disable=SC2086  # the function names are separate arguments
    run_one "$name" "$name" $args || status=1
  fi
done
wait "$beside_pid" || status=1
cat "$logs/beside.row"
exit $status
