# Benchmarks: built with the project so they never rot, but never run by ctest (timings live here and in
# BENCHMARKS.md, not in tests). The shell scripts beside them build and run them.
if(TARGET slamr_workstation_ui)
  add_executable(pipeline_load pipeline_load.cpp)
  target_link_libraries(pipeline_load PRIVATE slamr_workstation_ui slamr_warnings)
endif()
