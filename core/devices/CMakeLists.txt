# Device transport: one QSerialPort driver per device over the pure codecs in protocol/ (added by
# core/CMakeLists.txt before this folder), plus the hub that runs them on a device thread.
add_library(slamr_devices STATIC
  device_types.cpp
  device_clock.cpp
  device_driver.cpp
  device_time_filter.cpp
  hokuyo_driver.cpp
  id12_driver.cpp
  pioneer_driver.cpp
  port_detector.cpp
  device_hub.cpp)
set_target_properties(slamr_devices PROPERTIES AUTOMOC ON)
target_link_libraries(slamr_devices PUBLIC slamr_types slamr_protocol slamr_common Qt6::Core Qt6::SerialPort
                      PRIVATE slamr_warnings)

# In-test fake devices on pseudo-terminals, answering with the device-side codecs; the pseudo-terminal pair is
# the simulator's (core/sim/emulators, configured after this folder: CMake resolves the target at generation).
add_library(slamr_devices_testing STATIC
  testing/pty_port.cpp
  testing/fake_devices.cpp)
set_target_properties(slamr_devices_testing PROPERTIES AUTOMOC ON)
target_link_libraries(slamr_devices_testing PUBLIC slamr_protocol slamr_sim_emulators Qt6::Core PRIVATE slamr_warnings)

slamr_add_qtest(devices_test SOURCES drivers_test.cpp LIBS slamr_devices slamr_devices_testing)
slamr_add_gtest(device_time_test SOURCES device_time_filter_test.cpp device_time_filter.cpp)

# End to end against the simulator's device server (core/sim/emulators, configured after this folder)
# and, when the app is built, `slamr record` + `slamr map` through the real binary. Added once the
# whole tree is known, so either may be missing from a narrowed developer build.
function(slamr_devices_add_sim_tests devices_dir)
  if(NOT TARGET slamr_sim_emulators OR NOT TARGET slamr_eval OR NOT TARGET slamr_io)
    return()
  endif()
  slamr_add_qtest(devices_sim_test SPLIT SOURCES ${devices_dir}/sim_end_to_end_test.cpp
                  LIBS slamr_devices slamr_sim_emulators slamr_sim_world slamr_eval slamr_io slamr_slam)
  slamr_add_qtest(port_detector_test SOURCES ${devices_dir}/port_detector_test.cpp
                  LIBS slamr_devices slamr_sim_emulators slamr_sim_world)
  if(TARGET slamr)
    target_compile_definitions(devices_sim_test PRIVATE SLAMR_BINARY="$<TARGET_FILE:slamr>")
    add_dependencies(devices_sim_test slamr)
    set(record_cases recordThenMapMatchesGroundTruth:empty_square recordThenMapMatchesGroundTruth:square_8_objects
                     recordThenMapMatchesGroundTruth:semi_rectangular recordThenMapMatchesGroundTruth:office_loop
                     recordSurvivesEachDeviceUnpluggedAndReplugged recordStopsOnSignalAndSurvivesKill)
  endif()
  # Case by case: the recordings are real time (scaled), so side by side they take the longest one's time.
  # QtTest's default 300 s per test function is too close for the office-loop recording on a loaded machine (it
  # aborted the whole binary once under load 12 at a 2x clock).
  slamr_split_qtest(devices_sim_test CASES streamsFromTheSimulator readsTagsOnlyNearTheirObjects reconnectsAfterUnplug
                    decodesEveryIntactFrameUnderOnePercentFaults ${record_cases}
                    ENVIRONMENT QTEST_FUNCTION_TIMEOUT=900000)
endfunction()
cmake_language(EVAL CODE
  "cmake_language(DEFER DIRECTORY \"${PROJECT_SOURCE_DIR}\" CALL slamr_devices_add_sim_tests \"${CMAKE_CURRENT_SOURCE_DIR}\")")
