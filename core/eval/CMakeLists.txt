# Accuracy evaluation: Kümmerle et al. (2009) relations and the relation-based metric.
add_library(slamr_eval STATIC
  relations.cpp
  relations_metrics.cpp
  trajectory_compare.cpp
  trajectory_error.cpp
)
target_link_libraries(slamr_eval PUBLIC slamr_io slamr_common PRIVATE slamr_warnings)

slamr_add_gtest(eval_test
  SOURCES
    relations_test.cpp
    relations_metrics_test.cpp
    trajectory_compare_test.cpp
    trajectory_error_test.cpp
  LIBS slamr_eval)
