# The data every layer passes (scans, odometry, tag reads, grid snapshots, landmarks, the estimator's interface and
# options): headers only, apart from the algorithm, as Cartographer keeps sensor/ apart from mapping/.
add_library(slamr_types INTERFACE)
target_link_libraries(slamr_types INTERFACE slamr_common)

# Each SLAM option described once (key, flag, label, help, range, unit): the command line, the settings, the
# session text and the preferences page are generated from it. Qt-free.
add_library(slamr_option_table STATIC slam_option_table.cpp)
target_link_libraries(slamr_option_table PUBLIC slamr_types PRIVATE slamr_warnings)

slamr_add_gtest(slam_option_table_test SOURCES slam_option_table_test.cpp LIBS slamr_option_table)
