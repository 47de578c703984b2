# The testing libraries (a target named *_testing: one per layer, docs/architecture.md) are linked by tests and
# benchmarks only, never by a program or a library a program links. Reads the link table the configuration
# writes (tests/CMakeLists.txt, slamr_write_link_table): one line per target, "name|test_only|link,link,...",
# test_only 1 for a test binary, a benchmark or a helper program a test runs (slamr_mark_test_only).
# Checking each target's own links is enough: a library that linked a testing library would itself fail.
# Run as: cmake -DTABLE=<build>/link_table.txt -P check_testing_links.cmake
cmake_minimum_required(VERSION 3.25)

if(NOT EXISTS "${TABLE}")
  message(FATAL_ERROR "no link table at '${TABLE}': reconfigure the build")
endif()
file(STRINGS "${TABLE}" rows)
set(offenders "")
set(testing_libraries 0)
set(target_count 0)
foreach(row ${rows})
  string(REPLACE "|" ";" cells "${row}")
  list(LENGTH cells n)
  if(NOT n EQUAL 3)
    message(FATAL_ERROR "${TABLE}: malformed line '${row}'")
  endif()
  list(GET cells 0 name)
  list(GET cells 1 test_only)
  list(GET cells 2 links)
  math(EXPR target_count "${target_count} + 1")
  if(name MATCHES "_testing$")
    math(EXPR testing_libraries "${testing_libraries} + 1")
    continue()  # one layer's support may build on another's
  endif()
  if(test_only)
    continue()
  endif()
  string(REPLACE "," ";" links "${links}")
  foreach(link ${links})
    if(link MATCHES "_testing$")
      list(APPEND offenders "${name} links ${link}")
    endif()
  endforeach()
endforeach()

if(target_count EQUAL 0 OR testing_libraries EQUAL 0)
  message(FATAL_ERROR "${TABLE} lists ${target_count} targets and ${testing_libraries} testing libraries: nothing to check")
endif()
if(offenders)
  list(LENGTH offenders count)
  string(REPLACE ";" "\n" text "${offenders}")
  message(FATAL_ERROR "${count} target(s) that are not tests link a testing library (for tests and benchmarks only):\n${text}")
endif()
message(STATUS "${target_count} targets: the ${testing_libraries} testing libraries are linked by tests and benchmarks only")
