# File formats without Qt: CARMEN logs, map export (PGM + map_server YAML, PNG), trajectories.
add_library(slamr_io STATIC
  file_sink.cpp
  file_read.cpp
  text_parse.cpp
  line_reader.cpp
  carmen_types.cpp
  carmen_lines.cpp
  laser_offset_tracker.cpp
  carmen_reader.cpp
  carmen_writer.cpp
  map_image.cpp
  map_yaml.cpp
  pgm.cpp
  map_export.cpp
  trajectory_io.cpp
  tag_csv.cpp
)
# yaml-cpp reads map_server YAML as YAML (comments, block and flow lists), not line by line.
target_link_libraries(slamr_io PUBLIC slamr_types slamr_common ${OpenCV_LIBS} PRIVATE yaml-cpp slamr_warnings)

slamr_add_gtest(io_test
  SOURCES
    carmen_lines_test.cpp
    carmen_reader_test.cpp
    carmen_hostile_test.cpp
    carmen_datasets_test.cpp
    carmen_writer_test.cpp
    file_sink_test.cpp
    map_export_test.cpp
    map_yaml_test.cpp
    pgm_test.cpp
    trajectory_io_test.cpp
    tag_csv_test.cpp
    testing/write_faults_test.cpp
  LIBS slamr_io slamr_core_testing)
add_subdirectory(session)
