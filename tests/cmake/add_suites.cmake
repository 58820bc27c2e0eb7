# SPDX-License-Identifier: Apache-2.0
# Run after a GoogleTest executable is built (tests/CMakeLists.txt, rvr_add_test): lists its
# tests and writes the CTest file that registers them, one CTest test per suite, so that a
# run starts one process per suite instead of one per test (each start maps the shared
# libraries of OpenImageIO and the rest, which costs more than most tests). A slow or
# asan-heavy test is registered alone, as Suite.Name, so that a leg can take or leave it and
# the long ones run beside the rest; a suite's threaded tests share an entry of their own.
#
# Variables: EXECUTABLE, CTEST_FILE, WORKING_DIRECTORY, TIMEOUT, LABELS (the executable's own,
# ;-separated as "a|b"), SLOW, THREADED, ASAN_HEAVY (regexes of full test names, or empty).
cmake_minimum_required(VERSION 3.25)

execute_process(COMMAND "${EXECUTABLE}" --gtest_list_tests
                OUTPUT_VARIABLE listing RESULT_VARIABLE status ERROR_VARIABLE errors
                TIMEOUT 60)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${EXECUTABLE} --gtest_list_tests failed (${status}): ${errors}")
endif()
string(REPLACE "|" ";" base_labels "${LABELS}")

set(script "# CTest tests of ${EXECUTABLE}, written by tests/cmake/add_suites.cmake\n")
# add_entry(NAME FILTER LIMIT LABEL...): one CTest test running the tests FILTER names.
macro(add_entry entry filter limit)
  list(JOIN base_labels ";" _base)
  string(APPEND script
         "add_test([==[${entry}]==] [==[${EXECUTABLE}]==] [==[--gtest_filter=${filter}]==])\n"
         "set_tests_properties([==[${entry}]==] PROPERTIES WORKING_DIRECTORY "
         "[==[${WORKING_DIRECTORY}]==] TIMEOUT ${limit} LABELS [==[${_base};${ARGN}]==])\n")
endmacro()
function(matches variable test out)
  if(NOT "${${variable}}" STREQUAL "" AND test MATCHES "${${variable}}")
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

# Each suite's tests in three parts: those registered alone (slow or asan-heavy), those that
# run on several threads (one entry, labelled threads), the rest (one entry).
set(suite "")
set(suites "")
string(REPLACE "\n" ";" lines "${listing}")
foreach(line IN LISTS lines)
  string(REGEX REPLACE "#.*" "" line "${line}")  # "  Name  # GetParam() = ..."
  string(STRIP "${line}" name)
  if(name STREQUAL "")
    continue()
  endif()
  if(NOT line MATCHES "^ ")  # "Suite." starts a suite
    string(REGEX REPLACE "\\.$" "" suite "${name}")
    list(APPEND suites "${suite}")
    set(threaded_${suite} "")
    set(plain_${suite} "")
    continue()
  endif()
  set(test "${suite}.${name}")
  matches(SLOW "${test}" slow)
  matches(ASAN_HEAVY "${test}" heavy)
  matches(THREADED "${test}" threaded)
  if(slow OR heavy)
    set(labels "")
    if(slow)
      list(APPEND labels slow)
    else()
      list(APPEND labels fast)
    endif()
    if(heavy)
      list(APPEND labels asan-heavy)
    endif()
    if(threaded)
      list(APPEND labels threads)
    endif()
    add_entry("${test}" "${test}" ${TIMEOUT} ${labels})
  elseif(threaded)
    list(APPEND threaded_${suite} "${test}")
  else()
    list(APPEND plain_${suite} "${test}")
  endif()
endforeach()

# A suite's tests run in one process, so its limit is that of several.
math(EXPR suite_timeout "${TIMEOUT} * 3")
foreach(suite IN LISTS suites)
  list(JOIN threaded_${suite} ":" threaded)
  list(JOIN plain_${suite} ":" plain)
  if(plain AND threaded)
    add_entry("${suite}" "${plain}" ${suite_timeout} fast)
    add_entry("${suite} [threads]" "${threaded}" ${suite_timeout} fast threads)
  elseif(plain)
    add_entry("${suite}" "${plain}" ${suite_timeout} fast)
  elseif(threaded)
    add_entry("${suite}" "${threaded}" ${suite_timeout} fast threads)
  endif()
endforeach()
file(WRITE "${CTEST_FILE}" "${script}")
