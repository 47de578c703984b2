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

# The devices' test support (testing/): fake devices on pseudo-terminals, answering with the device-side codecs
# and the simulator's emulators (core/sim/emulators, configured after this folder: CMake resolves the target at
# generation). Linked by tests and benchmarks only, never by a program.
add_library(slamr_devices_testing STATIC
  testing/fake_device_port.cpp
  testing/fake_devices.cpp)
set_target_properties(slamr_devices_testing PROPERTIES AUTOMOC ON)
target_link_libraries(slamr_devices_testing PUBLIC slamr_protocol slamr_sim_emulators Qt6::Core PRIVATE slamr_warnings)

slamr_add_qtest(devices_test SOURCES drivers_test.cpp LIBS slamr_devices slamr_devices_testing)
slamr_add_gtest(device_time_test SOURCES device_time_filter_test.cpp device_time_filter.cpp)

# The port detector against the simulator's device server (core/sim/emulators, configured after this folder).
# Added once the whole tree is known, so a narrowed developer build without the simulator leaves it out. The
# drivers end to end against the simulator and `slamr record` cross layers: tests/sim_end_to_end_test.cpp.
function(slamr_devices_add_sim_tests devices_dir)
  if(NOT TARGET slamr_sim_emulators)
    return()
  endif()
  slamr_add_qtest(port_detector_test SOURCES ${devices_dir}/port_detector_test.cpp
                  LIBS slamr_devices slamr_sim_emulators slamr_sim_world)
endfunction()
cmake_language(EVAL CODE
  "cmake_language(DEFER DIRECTORY \"${PROJECT_SOURCE_DIR}\" CALL slamr_devices_add_sim_tests \"${CMAKE_CURRENT_SOURCE_DIR}\")")
