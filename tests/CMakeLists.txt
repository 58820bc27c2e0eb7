# SPDX-License-Identifier: Apache-2.0
# One GoogleTest executable per library, registered with CTest suite by suite.

# Each test's limit in seconds. Under a sanitizer the brute-force loops run several times
# slower even at -O1, and RaycastAgreement.EveryBuiltInSceneSameTriangleIds comes too near
# the plain build's limit on a loaded machine.
if(RVR_SANITIZE OR RVR_TSAN)
  set(RVR_TEST_TIMEOUT 1800)
else()
  set(RVR_TEST_TIMEOUT 600)
endif()

# One regex that matches the test names given as GoogleTest filters name them (Suite.Name,
# * for any run of characters), whole.
function(rvr_test_name_regex out)
  set(alternatives "")
  foreach(pattern IN LISTS ARGN)
    string(REPLACE "." "\\." pattern "${pattern}")
    string(REPLACE "*" ".*" pattern "${pattern}")
    list(APPEND alternatives "${pattern}")
  endforeach()
  list(JOIN alternatives "|" joined)
  set(${out} "^(${joined})$" PARENT_SCOPE)
endfunction()

# rvr_add_test(NAME SOURCES... LIBS... [LABELS label...] [SLOW test...] [THREADED test...]
#              [ASAN_HEAVY test...])
# Registers the executable's tests with CTest, one CTest test per GoogleTest suite (named as
# the suite), after each build (tests/cmake/add_suites.cmake): a process per test would spend
# most of the run mapping shared libraries. Each gets CTest labels, by which scripts/test.sh's
# legs choose their tests:
#   the executable's name (NAME less rvr_ and _tests: common, raycast, ...) and LABELS;
#   slow for the tests SLOW names, fast for every other one (`ctest -L fast`: the inner loop);
#   threads for the tests THREADED names, those that render on several threads (the
#     ThreadSanitizer leg runs them);
#   asan-heavy for the tests ASAN_HEAVY names, too slow under AddressSanitizer (the sanitize
#     leg leaves them out, the release leg runs them).
# A test that SLOW, THREADED or ASAN_HEAVY names is registered alone, as Suite.Name, and left
# out of its suite's entry. Tests are named as GoogleTest filters name them (Suite.Name, * for
# any run of characters).
function(rvr_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS;SLOW;THREADED;ASAN_HEAVY" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE RVR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  string(REGEX REPLACE "^rvr_(.*)_tests$" "\\1" suite "${name}")
  set(labels ${suite} ${ARG_LABELS})
  list(JOIN labels "|" labels)
  set(regexes "")
  foreach(keyword IN ITEMS SLOW THREADED ASAN_HEAVY)
    set(regex "")
    if(ARG_${keyword})
      rvr_test_name_regex(regex ${ARG_${keyword}})
    endif()
    list(APPEND regexes "-D${keyword}=${regex}")
  endforeach()
  set(ctest_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_suites.cmake")
  add_custom_command(
    TARGET ${name} POST_BUILD
    COMMAND "${CMAKE_COMMAND}" "-DEXECUTABLE=$<TARGET_FILE:${name}>" "-DCTEST_FILE=${ctest_file}"
            "-DWORKING_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}" "-DTIMEOUT=${RVR_TEST_TIMEOUT}"
            "-DLABELS=${labels}" ${regexes} -P "${PROJECT_SOURCE_DIR}/tests/cmake/add_suites.cmake"
    VERBATIM)
  # Read by CTest; an executable not built (a leg that builds only some) adds no tests.
  set(include_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_include.cmake")
  file(WRITE "${include_file}" "if(EXISTS [==[${ctest_file}]==])\n"
                               "  include([==[${ctest_file}]==])\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${include_file}")
endfunction()

add_subdirectory(common)
add_subdirectory(raycast)
add_subdirectory(raster)
add_subdirectory(app)
add_subdirectory(equivalence)
add_subdirectory(viz)
add_subdirectory(layering)
if(RVR_WITH_GL)
  add_subdirectory(gl)
endif()
if(RVR_FUZZ)
  add_subdirectory(fuzz)
endif()
