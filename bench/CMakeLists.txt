# Benchmarks: executables built with the project but never registered with ctest (timings are
# measured here and written up in BENCHMARKS.md, never asserted). bench/gui.sh builds and runs them.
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
