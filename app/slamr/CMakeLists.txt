# The headless command line: its commands live in a library so tests and benchmarks can reuse the jobs.
add_library(slamr_cli STATIC
  cli_numbers.cpp
  cli_options.cpp
  command_line.cpp
  progress_line.cpp
  slam_option_args.cpp
  estimator_feed.cpp
  map_job.cpp
  tag_outputs.cpp
  closure_job.cpp
  closure_input.cpp
  map_command.cpp
  eval_command.cpp
  sim_command.cpp
  record_command.cpp
  closure_command.cpp
  live_parts.cpp
  live_job.cpp
  run_outputs.cpp
  live_command.cpp
  world_command.cpp
  navigate_goal.cpp
  navigate_measure.cpp
  navigate_trace.cpp
  navigate_job.cpp
  navigate_pty.cpp
  navigate_command.cpp
  relocalisation_trial.cpp
  moved_objects_trial.cpp
  old_footprint.cpp
  relocalisation_drive.cpp
  continue_job.cpp
  continue_command.cpp
  cli_main.cpp)
# CLI11 (Debian libcli11-dev, header only) parses the words; the commands' headers name its CLI::App.
target_link_libraries(slamr_cli PUBLIC CLI11::CLI11 slamr_slam slamr_option_table slamr_io slamr_render slamr_eval slamr_sim_world slamr_sim_emulators slamr_nav PRIVATE slamr_devices slamr_runtime slamr_session Qt6::Core Qt6::SerialPort slamr_warnings)
target_link_libraries(slamr_cli PRIVATE slamr_version)  # app/slamr_version.h, from project(VERSION)

add_executable(slamr main.cpp)
target_link_libraries(slamr PRIVATE slamr_cli slamr_warnings)
if(SLAMR_TSAN_QT_SHIM)  # the device tests run `slamr record` / `slamr sim` as child processes
  target_link_libraries(slamr PRIVATE slamr_tsan_qt_shim)
endif()

slamr_add_gtest(cli_test SOURCES cli_numbers_test.cpp command_line_test.cpp closure_job_test.cpp slam_option_args_test.cpp LIBS slamr_cli)
slamr_add_gtest(moved_tags_test SOURCES moved_tags_test.cpp LIBS slamr_cli)
slamr_add_gtest(old_footprint_test SOURCES old_footprint_test.cpp LIBS slamr_cli)
slamr_add_gtest(relocalisation_test SOURCES relocalisation_test.cpp LIBS slamr_cli)
slamr_add_gtest(relocaliser_test SOURCES relocaliser_test.cpp LIBS slamr_cli)
slamr_add_gtest(relocalisation_drive_test SOURCES relocalisation_drive_test.cpp LIBS slamr_cli)
slamr_add_gtest(map_continue_test SOURCES map_continue_test.cpp LIBS slamr_cli slamr_session)
# The workstation's worker relocalising an opened session's map before it maps on (issue 18).
slamr_add_qtest(worker_relocalisation_test SOURCES worker_relocalisation_test.cpp LIBS slamr_cli slamr_runtime)

# The live path (ptys, drivers, worker) against the session rebuild and `slamr map` of its recording.
slamr_add_qtest(live_agreement_test SOURCES live_agreement_test.cpp LIBS slamr_cli slamr_runtime slamr_session)

# Every SLAM option through the command line, the session's option text and the settings (issue 19).
slamr_add_qtest(slam_option_surfaces_test SOURCES slam_option_surfaces_test.cpp LIBS slamr_cli slamr_runtime slamr_session)
