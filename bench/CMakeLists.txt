# Benchmarks: executables built with the project so they never rot, but never registered with ctest (timings
# are measured here and written up in BENCHMARKS.md, never asserted). The shell scripts beside them build and run
# them: gui.sh (gui_stall, canvas_frame), load.sh (pipeline_load).
add_library(slamr_bench_support STATIC sample_stats.cpp gui_thread_probe.cpp stall_watchdog.cpp)
set_target_properties(slamr_bench_support PROPERTIES AUTOMOC ON)
target_link_libraries(slamr_bench_support PUBLIC Qt6::Widgets PRIVATE slamr_warnings)

add_executable(gui_stall gui_stall.cpp)
target_link_libraries(gui_stall PRIVATE slamr_bench_support slamr_workstation_ui slamr_warnings)
# The simulator `slamr sim` comes from this build.
target_compile_definitions(gui_stall PRIVATE SLAMR_CLI_DIR="$<TARGET_FILE_DIR:slamr>")
add_dependencies(gui_stall slamr)

add_executable(canvas_frame canvas_frame.cpp synthetic_grid.cpp synthetic_overlays.cpp)
target_link_libraries(canvas_frame PRIVATE slamr_bench_support slamr_widgets slamr_warnings)

# Issue 7's load run: the simulator at k x real time into the live pipeline.
add_executable(pipeline_load pipeline_load.cpp)
target_link_libraries(pipeline_load PRIVATE slamr_workstation_ui slamr_warnings)

# File → Save / Open on long sessions.
add_executable(session_io_bench session_io_bench.cpp)
target_link_libraries(session_io_bench PRIVATE slamr_session slamr_warnings)

# Issue 17: the navigation planner on a 4000 x 4000 office map (Google Benchmark, libbenchmark-dev).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(nav_planner_bench nav_planner_bench.cpp office_grid.cpp)
  target_link_libraries(nav_planner_bench PRIVATE slamr_nav benchmark::benchmark slamr_warnings)
else()
  message(STATUS "Google Benchmark not found: nav_planner_bench is not built (apt-get install libbenchmark-dev)")
endif()
# bench/generalisation.sh's PNG of the distributions (OpenCV, which the project links already).
add_executable(distribution_plot distribution_plot.cpp)
target_link_libraries(distribution_plot PRIVATE ${OpenCV_LIBS} slamr_warnings)

# Issue 18: relocalisation from random starts of a saved map, checked on the simulator's truth (relocalisation.sh).
add_executable(relocalisation_trials relocalisation_trials.cpp)
target_link_libraries(relocalisation_trials PRIVATE slamr_cli slamr_warnings)

# Issue 18: tagged objects carried during a run or between sessions, scored on the simulator's truth (moved_objects.sh).
add_executable(moved_objects_trials moved_objects_trials.cpp)
target_link_libraries(moved_objects_trials PRIVATE slamr_cli slamr_warnings)
