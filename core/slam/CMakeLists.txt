add_library(slamr_slam
  branch_and_bound_matcher.cpp
  history_pruning.cpp
  input_guard.cpp
  likelihood_field.cpp
  loop_closure.cpp
  loop_closure_report.cpp
  map_update.cpp
  object_centre.cpp
  occupancy_grid.cpp
  pose_graph.cpp
  rfid_landmarks.cpp
  scan_history.cpp
  scan_matcher.cpp
  scan_points.cpp
  slam_r_estimator.cpp)
target_link_libraries(slamr_slam PUBLIC slamr_common PRIVATE slamr_warnings)

slamr_add_gtest(slam_test
  SOURCES
    history_pruning_test.cpp
    input_guard_test.cpp
    loop_closure_report_test.cpp
    loop_closure_test.cpp
    map_update_test.cpp
    object_centre_test.cpp
    occupancy_grid_test.cpp
    pose_graph_test.cpp
    rfid_landmarks_test.cpp
    scan_history_test.cpp
    scan_matcher_test.cpp
    slam_r_estimator_bad_input_test.cpp
    slam_r_estimator_loop_test.cpp
    slam_r_estimator_pruning_test.cpp
    slam_r_estimator_test.cpp
  LIBS slamr_slam)
