# Navigation, Qt-free: cost map, planner, path follower, laser safety layer, frontiers, tag goals, navigator.
# It reads the grid snapshot and measurement types of core/slam (header-only) and links no SLAM code.
add_library(slamr_nav
  cost_map.cpp
  global_planner.cpp
  path_follower.cpp
  safety_layer.cpp
  coast_path.cpp
  base_motion.cpp
  distance_field.cpp
  frontiers.cpp
  frontier_memory.cpp
  frontier_watch.cpp
  line_of_sight.cpp
  tag_goal.cpp
  recovery.cpp
  navigator.cpp
  scan_age.cpp
  truth_measures.cpp)
target_link_libraries(slamr_nav PUBLIC slamr_types slamr_common PRIVATE opencv_core opencv_imgproc slamr_warnings)

slamr_add_gtest(nav_test
  SOURCES
    cost_map_test.cpp
    global_planner_test.cpp
    path_follower_test.cpp
    safety_layer_test.cpp
    coast_path_test.cpp
    base_motion_test.cpp
    frontiers_test.cpp
    frontier_memory_test.cpp
    frontier_watch_test.cpp
    tag_goal_test.cpp
    navigator_test.cpp
    scan_age_test.cpp
    truth_measures_test.cpp
  LIBS slamr_nav)

# End to end on the in-process simulator with the SLAM-R estimator: links the simulator and SLAM (the library
# itself links neither).
slamr_add_gtest(nav_sim_test
  SOURCES nav_sim_end_to_end_test.cpp
  LIBS slamr_nav slamr_sim_world slamr_slam)
