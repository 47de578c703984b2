# Pure device codecs (no Qt, no I/O): SCIP 2.0, ID-12, ARCOS/P2OS.
add_library(slamr_protocol STATIC
  scip2_common.cpp
  scip2_host.cpp
  scip2_device.cpp
  id12.cpp
  p2os.cpp
  p2os_config.cpp
  p2os_health.cpp
  port_probe.cpp
)
target_link_libraries(slamr_protocol PUBLIC slamr_common PRIVATE slamr_warnings)

slamr_add_gtest(protocol_test
  SOURCES scip2_common_test.cpp scip2_host_test.cpp scip2_device_test.cpp scip2_hostile_test.cpp
          id12_test.cpp p2os_test.cpp p2os_config_test.cpp p2os_health_test.cpp port_probe_test.cpp
  LIBS slamr_protocol slamr_core_testing)
