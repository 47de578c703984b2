# Cross-cutting tests; unit tests live beside the code they test.
add_test(NAME layering_qt_free
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_qt_free.cmake)

# The checker must catch an offender, or it proves nothing: run it on a planted tree.
add_test(NAME layering_qt_free_detects_offender
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/qt_leak
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_qt_free.cmake)
set_tests_properties(layering_qt_free_detects_offender PROPERTIES WILL_FAIL TRUE)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
if(TARGET slamr AND TARGET slamr-workstation)
  add_subdirectory(package)
endif()

# The TSan shim for Qt is itself tested (only in a -fsanitize=thread build, see cmake/SlamrTsanQtShim.cmake):
# clean with the shim, each hand-off reported without it, a write after the post reported with it.
if(SLAMR_TSAN_QT_SHIM)
  slamr_add_qtest(tsan_qt_shim_test SOURCES support/tsan_qt_shim_test.cpp LIBS Qt6::Core)
  set(slamr_tsan_supp "suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp")
  set_property(TEST tsan_qt_shim_test APPEND PROPERTY ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1:${slamr_tsan_supp}")
  add_test(NAME tsan_qt_shim_no_extra_edge COMMAND tsan_qt_shim_test writesAfterThePostAreStillARace)
  set_tests_properties(tsan_qt_shim_no_extra_edge PROPERTIES
    ENVIRONMENT "SLAMR_TSAN_EXPECT_RACE=1;TSAN_OPTIONS=halt_on_error=0:${slamr_tsan_supp}"
    PASS_REGULAR_EXPRESSION "Location is global '[^']*g_after_post'")

  add_executable(tsan_qt_shim_control_test support/tsan_qt_shim_test.cpp)
  set_target_properties(tsan_qt_shim_control_test PROPERTIES AUTOMOC ON)
  target_link_libraries(tsan_qt_shim_control_test PRIVATE Qt6::Core Qt6::Test slamr_warnings)
  # Each hand-off is reported on the very variable the shim's edge covers (TSan names the global),
  # or, for the signal's argument copy, on the copy (a heap block, so only "data race" is asserted).
  foreach(case "writesBeforeAQueuedCallAreSeenByIt|Location is global '[^']*g_before_post'"
               "writesBeforeAQueuedSignalAreSeenByItsSlot|Location is global '[^']*g_before_signal'"
               "argumentsCopiedForAQueuedSignalAreSeenByItsSlot|WARNING: ThreadSanitizer: data race"
               "writesOfAFinishedThreadAreSeenAfterIsFinished|Location is global '[^']*g_in_thread'")
    string(REPLACE "|" ";" case "${case}")
    list(GET case 0 fn)
    list(GET case 1 expected)
    add_test(NAME tsan_qt_shim_control.${fn} COMMAND tsan_qt_shim_control_test ${fn})
    set_tests_properties(tsan_qt_shim_control.${fn} PROPERTIES
      ENVIRONMENT "TSAN_OPTIONS=halt_on_error=0:${slamr_tsan_supp}"
      PASS_REGULAR_EXPRESSION "${expected}")
  endforeach()
endif()
