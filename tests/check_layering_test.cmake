# The layering check must fail where it should, with the reason, and pass a clean tree, or it proves nothing.
# Plants small trees under WORK_DIR and runs CHECK (tests/check_qt_free.cmake) on each.
# Run as: cmake -DCHECK=... -DWORK_DIR=... -DQT_INCLUDE_DIR=... -P check_layering_test.cmake
cmake_minimum_required(VERSION 3.25)

set(failures "")

# Writes `files` ("path=content" pairs, content with \n) into a fresh tree named `name`.
function(plant name)
  file(REMOVE_RECURSE "${WORK_DIR}/${name}")
  file(MAKE_DIRECTORY "${WORK_DIR}/${name}")
  foreach(entry ${ARGN})
    string(FIND "${entry}" "=" eq)
    string(SUBSTRING "${entry}" 0 ${eq} path)
    math(EXPR start "${eq} + 1")
    string(SUBSTRING "${entry}" ${start} -1 content)
    file(WRITE "${WORK_DIR}/${name}/${path}" "${content}\n")
  endforeach()
endfunction()

# Runs the check on tree `name`: `expect` is PASS or a regex its failure output must match.
function(expect_check name expect)
  execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${WORK_DIR}/${name} -DQT_INCLUDE_DIR=${QT_INCLUDE_DIR}
                          -P ${CHECK}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  # CMake wraps long messages: compare with every run of white space as one space.
  string(REGEX REPLACE "[ \t\r\n]+" " " text "${out}${err}")
  if(expect STREQUAL "PASS")
    if(NOT rc EQUAL 0)
      set(failures "${failures}\n${name}: expected to pass, failed:\n${text}" PARENT_SCOPE)
    endif()
  elseif(rc EQUAL 0)
    set(failures "${failures}\n${name}: expected to fail with '${expect}', passed:\n${text}" PARENT_SCOPE)
  elseif(NOT text MATCHES "${expect}")
    set(failures "${failures}\n${name}: failed without '${expect}':\n${text}" PARENT_SCOPE)
  endif()
endfunction()

plant(clean "core/common/a.h=#pragma once" "core/slam/b.cpp=#include \"core/common/a.h\"\n#include <vector>")
expect_check(clean PASS)

plant(upward "core/common/a.h=#pragma once" "core/io/x.h=#pragma once"
      "core/slam/b.cpp=#include \"core/common/a.h\"\n  #  include \"core/io/x.h\"")
expect_check(upward "core/slam/b.cpp: core/slam may not include core/io/x.h")

plant(qt_in_slam "core/slam/c.cpp=#include <QString>")
expect_check(qt_in_slam "core/slam/c.cpp: core/slam may not include <QString> \\(QtCore\\)")

plant(widgets_in_runtime "core/runtime/d.cpp=#include <QtCore/QObject>\n#include <QWidget>")
expect_check(widgets_in_runtime "core/runtime/d.cpp: core/runtime may not include <QWidget> \\(QtWidgets\\)")

# A test helper may use what the folder's tests may; the same include in library code may not.
plant(test_only "core/slam/testing/s.h=#pragma once" "core/slam/e_test.cpp=#include \"core/slam/testing/s.h\""
      "core/slam/e.cpp=#include \"core/slam/testing/s.h\"")
expect_check(test_only "core/slam/e.cpp: core/slam may not include core/slam/testing/s.h")
plant(test_allowed "core/slam/testing/s.h=#pragma once" "core/slam/e_test.cpp=#include \"core/slam/testing/s.h\"")
expect_check(test_allowed PASS)
# Another layer's test support is not for this layer's tests.
plant(foreign_testing "core/io/testing/t.h=#pragma once" "core/slam/f_test.cpp=#include \"core/io/testing/t.h\"")
expect_check(foreign_testing "core/slam/f_test.cpp: core/slam may not include core/io/testing/t.h")

plant(no_row "core/nowhere/t.h=#pragma once")
expect_check(no_row "core/nowhere/t.h: its folder has no row")

plant(empty "README=no sources here")
expect_check(empty "no source files under")

expect_check(missing "is not a folder")

if(failures)
  message(FATAL_ERROR "the layering check misjudged a planted tree:${failures}")
endif()
message(STATUS "the layering check passes a clean tree and fails each planted offence with its reason")
