# The testing-library link check must fail where it should, with the reason, and pass a clean table.
# Run as: cmake -DCHECK=.../check_testing_links.cmake -DWORK_DIR=... -P check_testing_links_test.cmake
cmake_minimum_required(VERSION 3.25)

set(failures "")

# Runs the check on a table of `rows` (a ;-list of "name|test_only|links"): `expect` is PASS or a regex.
function(expect_table name expect)
  set(table "${WORK_DIR}/${name}.txt")
  string(REPLACE ";" "\n" text "${ARGN}")
  file(WRITE "${table}" "${text}\n")
  execute_process(COMMAND ${CMAKE_COMMAND} -DTABLE=${table} -P ${CHECK}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REGEX REPLACE "[ \t\r\n]+" " " out "${out}${err}")
  if(expect STREQUAL "PASS")
    if(NOT rc EQUAL 0)
      set(failures "${failures}\n${name}: expected to pass, failed:\n${out}" PARENT_SCOPE)
    endif()
  elseif(rc EQUAL 0)
    set(failures "${failures}\n${name}: expected to fail with '${expect}', passed:\n${out}" PARENT_SCOPE)
  elseif(NOT out MATCHES "${expect}")
    set(failures "${failures}\n${name}: failed without '${expect}':\n${out}" PARENT_SCOPE)
  endif()
endfunction()

file(MAKE_DIRECTORY "${WORK_DIR}")
set(clean "slamr_io|0|slamr_common" "slamr_core_testing|0|slamr_io" "slamr_ws_testing|0|slamr_core_testing"
          "io_test|1|slamr_io,slamr_core_testing" "slamr|0|slamr_io")
expect_table(clean PASS ${clean})
expect_table(program ".*slamr links slamr_core_testing" ${clean} "slamr|0|slamr_io,slamr_core_testing")
expect_table(library "slamr_cli links slamr_ws_testing" ${clean} "slamr_cli|0|slamr_ws_testing")
expect_table(no_testing_library "0 testing libraries: nothing to check" "slamr_io|0|slamr_common")
expect_table(malformed "malformed line" ${clean} "slamr_io|0")
file(REMOVE "${WORK_DIR}/missing.txt")
execute_process(COMMAND ${CMAKE_COMMAND} -DTABLE=${WORK_DIR}/missing.txt -P ${CHECK} RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_QUIET)
if(rc EQUAL 0)
  set(failures "${failures}\nmissing: a missing table passed")
endif()

if(failures)
  message(FATAL_ERROR "the testing-library link check misjudged a planted table:${failures}")
endif()
message(STATUS "the testing-library link check passes a clean table and fails each planted offence with its reason")
