# Runtime: Qt Core glue between the Qt-free core and the GUI (worker threads, settings).
add_library(slamr_runtime
  runtime_types.cpp
  slam_worker.cpp
  slam_worker_host.cpp
  settings_adapter.cpp
  device_feed.cpp
  log_replay.cpp)
set_target_properties(slamr_runtime PROPERTIES AUTOMOC ON)
target_link_libraries(slamr_runtime PUBLIC Qt6::Core slamr_types slamr_option_table slamr_common slamr_slam slamr_devices PRIVATE slamr_warnings)

slamr_add_qtest(slam_worker_test SOURCES slam_worker_test.cpp LIBS slamr_runtime slamr_slam)
slamr_add_qtest(settings_adapter_test SOURCES settings_adapter_test.cpp LIBS slamr_runtime)
slamr_add_qtest(log_replay_test SOURCES log_replay_test.cpp LIBS slamr_runtime)
