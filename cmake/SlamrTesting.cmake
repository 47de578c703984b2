# slamr_add_gtest(NAME SOURCES a_test.cpp ... LIBS lib ...)
# A GoogleTest executable registered with ctest; tests sit beside the code they test.
include(GoogleTest)
include(SlamrTsanQtShim)
function(slamr_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main slamr_warnings)
  target_compile_definitions(${name} PRIVATE SLAMR_DATASETS_DIR="${SLAMR_DATASETS_DIR}"
                                             SLAMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

# slamr_add_qtest(NAME SOURCES a_test.cpp ... LIBS lib ...)
# A QtTest executable, run under the offscreen platform so CI needs no display.
function(slamr_add_qtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt6::Test slamr_warnings)
  if(SLAMR_TSAN_QT_SHIM)
    target_link_libraries(${name} PRIVATE slamr_tsan_qt_shim)
  endif()
  target_compile_definitions(${name} PRIVATE SLAMR_DATASETS_DIR="${SLAMR_DATASETS_DIR}"
                                             SLAMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()
