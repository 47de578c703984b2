#!/usr/bin/env bash
# GUI responsiveness (issue 5): builds bench/gui_stall and bench/canvas_frame, runs each RUNS times under
# the offscreen platform and under a real X server (xvfb-run, 1920x1080x24), and prints the medians.
#   bash bench/gui.sh [BUILD_DIR] [OUT_DIR]
# env: RUNS (3), STALL_SECONDS (60), PLATFORMS ("offscreen xcb"), STAGES ("canvas stall navigate machine"; the summary
# reads whatever OUT_DIR holds, so one stage can be rerun alone). "machine" is the baseline: how late a plain 2 ms
# sleep loop wakes on this machine (bench/wakeup_latency.py), no Qt and no project code.
# "navigate" is the stall stage with the window's Explore driving the robot instead of a drive script (issue 17:
# the stall budget holds while navigating).
# Targets: longest GUI-thread stall < 20 ms during live mapping at sensor rate (1× simulator, 10 scans/s);
# canvas frame < 8 ms zoomed and panned over a 4000 × 4000 map. Raw outputs go to OUT_DIR (not committed).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-bench/out/gui}
runs=${RUNS:-3}
stall_s=${STALL_SECONDS:-60}
platforms=${PLATFORMS:-offscreen xcb}
stages=${STAGES:-canvas stall navigate machine}
mkdir -p "$out"

[ -f "$build/build.ninja" ] || cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
ninja -C "$build" -j2 gui_stall canvas_frame slamr > "$out/build.txt" || { tail -30 "$out/build.txt" >&2; exit 1; }

echo "machine: $(lscpu | awk -F: '/Model name/ { gsub(/^ +/, "", $2); print $2 }'), $(nproc) CPUs; load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"

on() {  # on PLATFORM COMMAND...: a real X server for xcb, none for offscreen
  local platform=$1; shift
  if [ "$platform" = xcb ]; then
    QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1920x1080x24" "$@"
  else
    QT_QPA_PLATFORM=offscreen "$@"
  fi
}

# median FIELD FILES...: the median of FIELD=value over the RESULT lines (one per file) that carry it.
median() {
  local field=$1; shift
  grep -h "^RESULT" "$@" | grep -o "\b$field=[0-9.]*" | cut -d= -f2 | sort -g |
    awk '{ v[NR] = $1 } END { if (NR == 0) print "—"; else if (NR % 2) print v[(NR + 1) / 2]; else printf "%.3f\n", (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}
values() {  # values FIELD FILES...: every run's value, comma-separated
  local field=$1; shift
  grep -h "^RESULT" "$@" | grep -o "\b$field=[0-9.]*" | cut -d= -f2 | paste -sd, | sed 's/,/, /g'
}

# canvas_frame prints one RESULT line per zoom; split them into one file per zoom and run.
for platform in $platforms; do
  [[ " $stages " == *" canvas "* ]] || break
  rm -f "$out"/canvas-"$platform"-*
  for run in $(seq 1 "$runs"); do
    f="$out/canvas-$platform-$run.txt"
    on "$platform" "$build/bench/canvas_frame" > "$f"
    for zoom in fit 0.7:1 1:1 4x; do grep "^RESULT zoom=$zoom " "$f" > "$out/canvas-$platform-${zoom/:/to}-$run.result"; done
    grep -E "^RESULT (first|incremental|grown)" "$f" > "$out/canvas-$platform-upload-$run.result"
  done
done

for platform in $platforms; do
  [[ " $stages " == *" stall "* ]] || break
  rm -f "$out"/stall-"$platform"-square_8_objects-* "$out"/stall-"$platform"-office_loop-*
  for drive in square_8_objects office_loop; do
    for run in $(seq 1 "$runs"); do
      on "$platform" "$build/bench/gui_stall" --world "$drive" --drive "$drive" --seconds "$stall_s" \
        > "$out/stall-$platform-$drive-$run.txt"
    done
  done
done

# Explore from each world's start: no drive script, the robot is the navigator's from the first scan.
for platform in $platforms; do
  [[ " $stages " == *" navigate "* ]] || break
  rm -f "$out"/stall-"$platform"-explore_*
  for world in office_loop; do  # the longest explore: still navigating when a 60 s recording ends
    for run in $(seq 1 "$runs"); do
      on "$platform" "$build/bench/gui_stall" --world "$world" --explore --seconds "$stall_s" \
        > "$out/stall-$platform-explore_$world-$run.txt"
    done
  done
done

if [[ " $stages " == *" machine "* ]]; then
  python3 bench/wakeup_latency.py "$stall_s" > "$out/wakeup.txt"
fi

echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
[ -f "$out/wakeup.txt" ] && echo "machine baseline, a plain 2 ms sleep loop: $(cat "$out/wakeup.txt")"
echo
echo "### Canvas frame, 4000 × 4000 map, 1600 × 1000 canvas (median of $runs runs; target < 8 ms)"
echo
echo "| platform | zoom | frame median (ms) | frame p99 (ms) | frame max (ms) | paint median (ms) | paint p99 (ms) | paint CPU p99 / max (ms) | frame p99 per run |"
echo "|---|---|---|---|---|---|---|---|---|"
for platform in $platforms; do
  for zoom in fit 0.7to1 1to1 4x; do
    files=("$out"/canvas-$platform-$zoom-*.result)
    [ -e "${files[0]}" ] || continue
    echo "| $platform | ${zoom/to/:} | $(median frame_median_ms "${files[@]}") | $(median frame_p99_ms "${files[@]}") | $(median frame_max_ms "${files[@]}") | $(median paint_median_ms "${files[@]}") | $(median paint_p99_ms "${files[@]}") | $(median paint_cpu_p99_ms "${files[@]}") / $(median paint_cpu_max_ms "${files[@]}") | $(values frame_p99_ms "${files[@]}") |"
  done
done
echo
echo "| platform | first upload, setMap wall / CPU (ms) | first frame (ms) | incremental setMap median / max (ms) | its CPU, median (ms) | frame after it, median (ms) | grid grown, setMap wall / CPU (ms) |"
echo "|---|---|---|---|---|---|---|"
for platform in $platforms; do
  files=("$out"/canvas-$platform-upload-*.result)
  [ -e "${files[0]}" ] || continue
  echo "| $platform | $(median first_upload_ms "${files[@]}") / $(median first_upload_cpu_ms "${files[@]}") | $(median first_frame_ms "${files[@]}") | $(median incremental_median_ms "${files[@]}") / $(median incremental_max_ms "${files[@]}") | $(median incremental_cpu_median_ms "${files[@]}") | $(median incremental_frame_median_ms "${files[@]}") | $(median grown_ms "${files[@]}") / $(median grown_cpu_ms "${files[@]}") |"
done
echo
echo "### GUI-thread stalls during live simulated mapping, ${stall_s} s at 1× (median of $runs runs; target < 20 ms)"
echo
echo "| platform | drive | scans | longest dispatch (ms) | dispatch p99 (ms) | dispatches > 20 ms | longest heartbeat gap (ms) | gap p99 (ms) | gaps > 20 ms | most CPU in one dispatch (ms) | longest dispatch, less CPU wait (ms) | longest gap, less CPU wait (ms) | such gaps > 20 ms | longest gap per run (ms) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for platform in $platforms; do
  for drive in square_8_objects office_loop explore_office_loop; do
    files=("$out"/stall-$platform-$drive-*.txt)
    [ -e "${files[0]}" ] || continue
    echo "| $platform | $drive | $(median scans "${files[@]}") | $(median dispatch_max_ms "${files[@]}") | $(median dispatch_p99_ms "${files[@]}") | $(median dispatch_stalls "${files[@]}") | $(median gap_max_ms "${files[@]}") | $(median gap_p99_ms "${files[@]}") | $(median gap_stalls "${files[@]}") | $(median dispatch_cpu_max_ms "${files[@]}") | $(median dispatch_own_max_ms "${files[@]}") | $(median gap_own_max_ms "${files[@]}") | $(median gap_own_stalls "${files[@]}") | $(values gap_max_ms "${files[@]}") |"
  done
done
