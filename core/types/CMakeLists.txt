# The data every layer passes (scans, odometry, tag reads, grid snapshots, landmarks, the estimator's interface and
# options): headers only, apart from the algorithm, as Cartographer keeps sensor/ apart from mapping/.
add_library(slamr_types INTERFACE)
target_link_libraries(slamr_types INTERFACE slamr_common)
