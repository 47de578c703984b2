# The workstation's session file: one SQLite database holding the raw stream, tags, trajectory, map and options.
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)

add_library(slamr_session STATIC
  byte_codec.cpp
  measurement_blob.cpp
  grid_blob.cpp
  slam_options_text.cpp
  sqlite_db.cpp
  session_schema.cpp
  session_writer.cpp
  session_reader.cpp
  session_save_as.cpp
)
target_link_libraries(slamr_session PUBLIC slamr_io slamr_option_table SQLite::SQLite3 Threads::Threads PRIVATE slamr_warnings)

slamr_add_gtest(session_test
  SOURCES
    measurement_blob_test.cpp
    slam_options_text_test.cpp
    session_round_trip_test.cpp
    session_version_test.cpp
    session_crash_test.cpp
    session_save_as_test.cpp
    session_append_error_test.cpp
  LIBS slamr_session slamr_core_testing)
