# The layering of docs/architecture.md as a check: every project include ("core/...", "widgets/...", "app/...",
# "tests/...") and every Qt include of every source file must be allowed by the table below for the file's folder.
# Run as: cmake -DSOURCE_DIR=<repository> -DQT_INCLUDE_DIR=<the folder holding QtCore/, QtGui/, ...> -P check_qt_free.cmake
#
# A file belongs to the deepest folder of the table that holds it (core/io/session/x.cpp to core/io/session,
# a new core/slam/front_end/y.cpp to core/slam); an included header likewise. A folder may always include itself.
# "may include" lists folders and Qt modules (by their include folder: QtCore, QtSerialPort, QtGui, QtWidgets,
# QtTest). Test files (a name with "test" as a word: x_test.cpp, test_files.h, session_test_util.cpp) may also
# include what the last column lists. A source file outside every folder of the table fails the check (a new
# folder needs its row), and so does a tree with no source files at all (a wrong SOURCE_DIR).
#
# Test support lives in a testing/ folder beside the code it serves (core/io/testing, app/workstation/testing, ...):
# each has its row, and only the tests of its layer list it. Cross-layer tests live in tests/ (its own row).
cmake_minimum_required(VERSION 3.25)  # policies of a script run with -P (empty list elements kept)
set(layering_rules
  # folder                        | may include                                                           | tests may also include
  "core/common                   |                                                                      |"
  "core/types                    | core/common                                                          |"
  "core/slam                     | core/common core/types                                               | core/slam/testing"
  "core/slam/testing             | core/common core/types                                               |"
  "core/io                       | core/common core/types                                               | core/io/testing"
  "core/io/testing               | core/common core/io                                                  |"
  "core/io/session               | core/common core/types core/io                                       | core/io/testing core/io/session/testing"
  "core/io/session/testing       | core/common core/types core/io core/io/session                       |"
  "core/eval                     | core/common core/io                                                  |"
  "core/devices/protocol         | core/common                                                          | core/devices/protocol/testing"
  "core/devices/protocol/testing | core/common core/devices/protocol                                    |"
  "core/devices                  | core/common core/types core/devices/protocol QtCore QtSerialPort     | core/devices/testing tests/support QtTest core/sim core/sim/emulators"
  "core/devices/testing          | core/common core/devices/protocol core/sim core/sim/emulators QtCore |"
  "core/sim                      | core/common core/types                                               |"
  "core/sim/emulators            | core/common core/devices/protocol core/sim                           |"
  "core/nav                      | core/common core/types                                               | core/nav/testing core/sim core/slam"
  "core/nav/testing              | core/common core/types core/nav                                      |"
  "core/render/layout            | core/common core/types                                               |"
  "core/render                   | core/common core/types core/io core/render/layout QtCore QtGui QtSvg | QtTest"
  "core/runtime                  | core/common core/types core/slam core/devices QtCore                 | tests/support QtTest"
  "widgets                       | core/common core/types core/io core/runtime QtCore QtGui QtWidgets QtSerialPort| QtTest"
  "app                           |                                                                      |"  # app/slamr_version.h (generated from project(VERSION))
  "app/slamr                     | app core/common core/types core/slam core/nav core/io core/io/session core/eval core/render core/sim core/sim/emulators core/devices core/runtime QtCore QtGui | QtTest"
  "app/workstation               | app core/common core/types core/slam core/nav core/io core/io/session core/devices core/eval core/render core/sim core/runtime widgets app/slamr QtCore QtGui QtWidgets | app/workstation/testing core/nav/testing core/slam/testing core/io/session/testing tests/support QtTest core/sim/emulators"
  "app/workstation/testing       | app/workstation app core/common core/types core/slam core/nav core/io core/io/session core/devices core/runtime widgets core/nav/testing core/slam/testing core/io/session/testing QtCore QtGui QtWidgets QtTest |"
  "fuzz                          | core/common core/types core/slam core/io core/io/session core/eval core/devices/protocol core/sim |"
  "bench                         | core/common core/types core/slam core/nav core/io core/io/session core/runtime widgets app/workstation app/slamr QtCore QtGui QtWidgets |"
  "tests                         | core/common core/types core/slam core/io core/eval core/sim core/sim/emulators core/devices core/devices/protocol QtCore | tests/support QtTest"  # cross-layer tests
  "tests/support                 | core/common core/types QtCore                                        | QtTest"
)
set(scanned_roots core widgets app fuzz bench tests)

if(NOT IS_DIRECTORY "${SOURCE_DIR}")
  message(FATAL_ERROR "SOURCE_DIR '${SOURCE_DIR}' is not a folder")
endif()
if(NOT IS_DIRECTORY "${QT_INCLUDE_DIR}/QtCore")
  message(FATAL_ERROR "QT_INCLUDE_DIR '${QT_INCLUDE_DIR}' has no QtCore/: cannot tell a Qt header's module")
endif()

# rule_<folder> and tests_<folder>: what the table allows.
set(rule_folders "")
foreach(row ${layering_rules})
  string(REPLACE "|" ";" cells "${row}")
  list(GET cells 0 folder)
  list(GET cells 1 allowed)
  list(GET cells 2 test_allowed)
  string(STRIP "${folder}" folder)
  separate_arguments(allowed UNIX_COMMAND "${allowed}")
  separate_arguments(test_allowed UNIX_COMMAND "${test_allowed}")
  list(APPEND rule_folders "${folder}")
  set(rule_${folder} ${allowed})
  set(tests_${folder} ${test_allowed})
endforeach()

# The deepest folder of the table holding `path` (a folder relative to SOURCE_DIR), or "" when none does.
function(folder_of path out)
  set(best "")
  foreach(folder ${rule_folders})
    string(LENGTH "${folder}" n)
    string(LENGTH "${best}" best_n)
    if((path STREQUAL folder OR path MATCHES "^${folder}/") AND n GREATER best_n)
      set(best "${folder}")
    endif()
  endforeach()
  set(${out} "${best}" PARENT_SCOPE)
endfunction()

# The Qt modules (QtCore, ...) that provide header `name` ("QString" or "QtCore/qstring.h"); cached per name.
function(qt_modules_of name out)
  if(name MATCHES "^(Qt[A-Za-z]*)/")
    set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
    return()
  endif()
  get_property(known GLOBAL PROPERTY qt_modules_of_${name} SET)
  if(NOT known)
    file(GLOB hits RELATIVE "${QT_INCLUDE_DIR}" "${QT_INCLUDE_DIR}/Qt*/${name}")
    set(modules "")
    foreach(hit ${hits})
      get_filename_component(module "${hit}" DIRECTORY)
      list(APPEND modules "${module}")
    endforeach()
    set_property(GLOBAL PROPERTY qt_modules_of_${name} "${modules}")
  endif()
  get_property(modules GLOBAL PROPERTY qt_modules_of_${name})
  set(${out} "${modules}" PARENT_SCOPE)
endfunction()

set(include_regex "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"]")
set(project_regex "^(core|widgets|app|tests|fuzz|bench)/")
set(qt_regex "^(Q[A-Za-z]+|Qt[A-Za-z]*/.+)$")
set(offenders "")
set(file_count 0)
foreach(root ${scanned_roots})
  file(GLOB_RECURSE files RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/${root}/*.h" "${SOURCE_DIR}/${root}/*.hpp"
       "${SOURCE_DIR}/${root}/*.cpp")
  foreach(f ${files})
    math(EXPR file_count "${file_count} + 1")
    get_filename_component(dir "${f}" DIRECTORY)
    get_filename_component(name "${f}" NAME)
    folder_of("${dir}" folder)
    if(folder STREQUAL "")
      list(APPEND offenders "${f}: its folder has no row in the table of tests/check_qt_free.cmake")
      continue()
    endif()
    set(allowed ${rule_${folder}})
    if(name MATCHES "(^|_)test(s|_|\\.)")
      list(APPEND allowed ${tests_${folder}})
    endif()
    file(STRINGS "${SOURCE_DIR}/${f}" lines REGEX "${include_regex}")
    foreach(line ${lines})
      string(REGEX MATCH "${include_regex}" unused "${line}")
      set(header "${CMAKE_MATCH_1}")
      if(header MATCHES "${project_regex}")
        get_filename_component(header_dir "${header}" DIRECTORY)
        folder_of("${header_dir}" target)
        if(target STREQUAL folder OR (NOT target STREQUAL "" AND target IN_LIST allowed))
          continue()
        endif()
        list(APPEND offenders "${f}: ${folder} may not include ${header}")
      elseif(header MATCHES "${qt_regex}")
        qt_modules_of("${header}" modules)
        if(modules STREQUAL "")
          list(APPEND offenders "${f}: <${header}> is in no Qt module under ${QT_INCLUDE_DIR}")
          continue()
        endif()
        set(ok FALSE)
        foreach(module ${modules})
          if(module IN_LIST allowed)
            set(ok TRUE)
          endif()
        endforeach()
        if(NOT ok)
          list(JOIN modules "/" module_text)
          list(APPEND offenders "${f}: ${folder} may not include <${header}> (${module_text})")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()

if(file_count EQUAL 0)
  message(FATAL_ERROR "no source files under ${SOURCE_DIR} (${scanned_roots}): wrong SOURCE_DIR?")
endif()
if(offenders)
  list(LENGTH offenders count)
  string(REPLACE ";" "\n" text "${offenders}")
  message(FATAL_ERROR "${count} include(s) break the layering (see the table in tests/check_qt_free.cmake):\n${text}")
endif()
message(STATUS "${file_count} files: every include is allowed by the layering table")
