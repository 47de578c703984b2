# slamr_add_gtest(NAME SOURCES a_test.cpp ... LIBS lib ...)
# A GoogleTest executable registered with ctest; tests sit beside the code they test.
include(GoogleTest)
include(SlamrTsanQtShim)
# Test code is compiled at -O1 in every build type: an -O3 optimiser pass over a GoogleTest file costs more than
# the rest of its compile (protocol_test's batch: 17-21 CPU-s at -O3, 9.5 at -O1) and buys nothing a test needs.
# The code under test (every library a test links) keeps the build type's flags, so the suite still tests the
# optimised product.
function(slamr_test_optimisation name)
  target_compile_options(${name} PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O1>)
endfunction()

# GoogleTest's header costs every test file about 1.5 s of a 5 s compile: it is parsed once, into a precompiled
# header that each GoogleTest target reuses. GCC refuses a header precompiled with other code-model flags, and the
# targets that link Qt get -fPIC from it: so every one is compiled with -fPIC. GCC 12 loses the system-header mark
# of libstdc++ code reached through a precompiled header, so its optimiser's false positives inside std::string
# (-Warray-bounds from memcpy, even at -O1: relations_test.cpp compiles clean without the header) become errors:
# with GCC 12 the precompiled headers are used only in the sanitizer builds, whose instrumentation keeps those
# warnings quiet, and where the suite is built a second time.
option(SLAMR_TEST_PCH "Precompile GoogleTest's and Qt's common headers for the test targets" ON)
set(slamr_test_pch_blocked FALSE)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13
   AND CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  set(slamr_test_pch_blocked TRUE)
endif()
function(slamr_gtest_pch name)
  if(NOT SLAMR_TEST_PCH OR slamr_test_pch_blocked)
    return()
  endif()
  if(NOT TARGET slamr_gtest_pch)
    add_library(slamr_gtest_pch OBJECT ${PROJECT_SOURCE_DIR}/cmake/gtest_pch.cpp)
    target_link_libraries(slamr_gtest_pch PRIVATE GTest::gtest slamr_warnings)
    slamr_test_definitions(slamr_gtest_pch)
    slamr_test_optimisation(slamr_gtest_pch)
    target_compile_options(slamr_gtest_pch PRIVATE -fPIC)
    target_precompile_headers(slamr_gtest_pch PRIVATE <gtest/gtest.h>)
  endif()
  target_compile_options(${name} PRIVATE -fPIC)
  target_precompile_headers(${name} REUSE_FROM slamr_gtest_pch)
endfunction()

# The QtTest targets share one precompiled header of Qt's common class headers (a QtTest file spends about half its
# compile parsing Qt: session_controller_test's batch 11 CPU-s without, 7 with). GCC takes a precompiled header
# only where every macro it saw is defined as when it was made, and each test target defines its own
# QT_TESTCASE_BUILDDIR and its Qt modules' QT_*_LIB, which <QTest> reads: so the header leaves <QTest> out and is
# made with Qt's include folders but none of those definitions.
function(slamr_qtest_pch name)
  if(NOT SLAMR_TEST_PCH OR slamr_test_pch_blocked)
    return()
  endif()
  if(NOT TARGET slamr_qtest_pch)
    add_library(slamr_qtest_pch OBJECT ${PROJECT_SOURCE_DIR}/cmake/qtest_pch.cpp)
    foreach(module Core Gui Widgets)
      target_include_directories(slamr_qtest_pch SYSTEM PRIVATE
                                 $<TARGET_PROPERTY:Qt6::${module},INTERFACE_INCLUDE_DIRECTORIES>)
    endforeach()
    # Qt's own build-type macro, as Qt6::Core gives it to every target that links it.
    target_compile_definitions(slamr_qtest_pch PRIVATE $<$<NOT:$<CONFIG:Debug>>:QT_NO_DEBUG>)
    target_link_libraries(slamr_qtest_pch PRIVATE slamr_warnings)
    slamr_test_optimisation(slamr_qtest_pch)
    target_compile_options(slamr_qtest_pch PRIVATE -fPIC)
    target_precompile_headers(slamr_qtest_pch PRIVATE <algorithm> <functional> <map> <memory> <optional> <string>
                              <vector> <QCoreApplication> <QFile> <QImage> <QLabel> <QObject> <QPushButton>
                              <QSettings> <QString> <QTemporaryDir> <QThread> <QTimer> <QWidget>)
  endif()
  target_compile_options(${name} PRIVATE -fPIC)
  target_precompile_headers(${name} REUSE_FROM slamr_qtest_pch)
endfunction()

# slamr_mark_test_only(TARGET): a target that exists for tests or benchmarks (a test binary, a helper program a
# test runs), so it may link a testing library (*_testing). Every other target may not: the link table written at
# the end of configuration (tests/CMakeLists.txt) is checked by ctest testing_libraries_only_in_tests.
function(slamr_mark_test_only name)
  set_property(TARGET ${name} PROPERTY SLAMR_TEST_ONLY TRUE)
endfunction()

function(slamr_test_definitions name)
  target_compile_definitions(${name} PRIVATE SLAMR_DATASETS_DIR="${SLAMR_DATASETS_DIR}"
                                             SLAMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

function(slamr_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  slamr_mark_test_only(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main slamr_warnings)
  slamr_test_definitions(${name})
  slamr_test_optimisation(${name})
  slamr_gtest_pch(${name})
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

# slamr_add_qtest(NAME [SPLIT] SOURCES a_test.cpp ... LIBS lib ...)
# A QtTest executable, run under the offscreen platform so CI needs no display. SPLIT: no ctest entry for the
# whole binary; slamr_split_qtest registers its cases.
function(slamr_add_qtest name)
  cmake_parse_arguments(ARG "SPLIT" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  slamr_mark_test_only(${name})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt6::Test slamr_warnings)
  if(SLAMR_TSAN_QT_SHIM)
    target_link_libraries(${name} PRIVATE slamr_tsan_qt_shim)
  endif()
  target_compile_definitions(${name} PRIVATE SLAMR_DATASETS_DIR="${SLAMR_DATASETS_DIR}"
                                             SLAMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  slamr_test_optimisation(${name})
  slamr_qtest_pch(${name})
  if(NOT ARG_SPLIT)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
endfunction()

# slamr_split_qtest(NAME CASES function function:row ... [ENVIRONMENT VAR=value ...])
# Registers each QtTest function (or data row) of a slamr_add_qtest(... SPLIT) target as its own ctest entry, so
# ctest -j runs a long end-to-end binary's cases side by side instead of one after another, and adds
# NAME.cases_complete, which fails when the binary has a test function that no case names (a new function would
# otherwise never run in CI).
function(slamr_split_qtest name)
  cmake_parse_arguments(ARG "" "" "CASES;ENVIRONMENT" ${ARGN})
  set(environment QT_QPA_PLATFORM=offscreen ${ARG_ENVIRONMENT})
  foreach(case ${ARG_CASES})
    string(REPLACE ":" "." case_name "${case}")
    add_test(NAME ${name}.${case_name} COMMAND ${name} ${case})
    set_tests_properties(${name}.${case_name} PROPERTIES ENVIRONMENT "${environment}")
  endforeach()
  add_test(NAME ${name}.cases_complete
           COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:${name}> "-DCASES=${ARG_CASES}"
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_qtest_cases.cmake)
endfunction()
