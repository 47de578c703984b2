# Cross-cutting tests; unit tests live beside the code they test.
# The layering table of check_qt_free.cmake over the whole tree. The check tells a Qt header's module by the
# folder that holds it: the one holding QtCore/, QtGui/, ... beside Qt6::Core's own include folder.
get_target_property(slamr_qt_core_includes Qt6::Core INTERFACE_INCLUDE_DIRECTORIES)
foreach(dir ${slamr_qt_core_includes})
  if(dir MATCHES "/QtCore$")
    get_filename_component(slamr_qt_include_dir "${dir}" DIRECTORY)
  endif()
endforeach()
add_test(NAME layering_dependencies
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DQT_INCLUDE_DIR=${slamr_qt_include_dir}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_qt_free.cmake)

# The checker must catch offenders (an upward include, Qt in a Qt-free folder, a folder without a row, no files
# at all, a missing folder) or it proves nothing: run it on planted temporary trees.
add_test(NAME layering_check_detects_offences
         COMMAND ${CMAKE_COMMAND} -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/check_qt_free.cmake
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/layering_trees -DQT_INCLUDE_DIR=${slamr_qt_include_dir}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering_test.cmake)

# The testing libraries (*_testing) are linked by tests and benchmarks only: once every folder is configured, each
# target's links go into a table (name|test_only|links) that check_testing_links.cmake reads. Test-only targets are
# those marked by slamr_mark_test_only (every slamr_add_gtest/qtest) and those defined under bench/ and tests/.
function(slamr_collect_targets dir out)
  get_property(targets DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY "${dir}" PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    slamr_collect_targets("${sub}" more)
    list(APPEND targets ${more})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()
function(slamr_write_link_table table)
  slamr_collect_targets("${PROJECT_SOURCE_DIR}" targets)
  set(lines "")
  foreach(target ${targets})
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "UTILITY")
      continue()
    endif()
    set(links "")
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(links ${target} LINK_LIBRARIES)
    endif()
    get_target_property(interface_links ${target} INTERFACE_LINK_LIBRARIES)
    set(names "")
    foreach(link ${links} ${interface_links})
      # $<LINK_ONLY:name> and other generator expressions: keep the target names inside them.
      string(REGEX MATCHALL "[A-Za-z0-9_.+-]+(::[A-Za-z0-9_.+-]+)*" words "${link}")
      list(APPEND names ${words})
    endforeach()
    list(REMOVE_DUPLICATES names)
    list(FILTER names EXCLUDE REGEX "NOTFOUND$|^[A-Z_]+$")  # not found, or a generator expression's name
    get_target_property(dir ${target} SOURCE_DIR)
    get_target_property(test_only ${target} SLAMR_TEST_ONLY)
    if(dir MATCHES "^${PROJECT_SOURCE_DIR}/(bench|tests)(/|$)")
      set(test_only TRUE)
    endif()
    if(test_only)
      set(test_only 1)
    else()
      set(test_only 0)
    endif()
    list(JOIN names "," names)
    string(APPEND lines "${target}|${test_only}|${names}\n")
  endforeach()
  file(WRITE "${table}" "${lines}")
endfunction()
set(slamr_link_table "${CMAKE_BINARY_DIR}/link_table.txt")
cmake_language(EVAL CODE
  "cmake_language(DEFER DIRECTORY \"${PROJECT_SOURCE_DIR}\" CALL slamr_write_link_table \"${slamr_link_table}\")")
add_test(NAME testing_libraries_only_in_tests
         COMMAND ${CMAKE_COMMAND} -DTABLE=${slamr_link_table} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_testing_links.cmake)
add_test(NAME testing_link_check_detects_offences
         COMMAND ${CMAKE_COMMAND} -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/check_testing_links.cmake
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/testing_link_tables
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_testing_links_test.cmake)

# The C++ lines changed since SLAMR_FORMAT_BASE (default: where the branch left main) follow .clang-format; the
# self-test proves the check fails on a changed off-style line and ignores untouched ones. Both skip (77) with a
# message when clang-format or git is missing, or the source is not a git checkout.
add_test(NAME format_changed_lines COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh)
add_test(NAME format_check_detects_offences
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_format_test.sh ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(format_changed_lines format_check_detects_offences PROPERTIES SKIP_RETURN_CODE 77)

# The drivers end to end against the simulator's device server and, when the app is built, `slamr record` +
# `slamr map` through the real binary, scored on the ground truth: devices, sim, io, eval and slam together.
if(TARGET slamr_devices AND TARGET slamr_sim_emulators AND TARGET slamr_eval AND TARGET slamr_io)
  slamr_add_qtest(devices_sim_test SPLIT SOURCES sim_end_to_end_test.cpp
                  LIBS slamr_devices slamr_sim_emulators slamr_sim_world slamr_eval slamr_io slamr_slam)
  set(record_cases "")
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
  # The longest case (a 400 s lap at 5x) starts first, so the rest runs beside it instead of after it (ctest
  # orders a fresh tree by COST until it has measured times of its own).
  if(TARGET slamr)
    set_tests_properties(devices_sim_test.recordThenMapMatchesGroundTruth.office_loop PROPERTIES COST 500)
  endif()
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
# The package test builds and installs a .deb: a sanitizer build has nothing to add to it (CMakePresets.json).
option(SLAMR_PACKAGE_TEST "Test the Debian package in a clean root (needs mmdebstrap, else skips)" ON)
if(TARGET slamr AND TARGET slamr-workstation AND SLAMR_PACKAGE_TEST)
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
