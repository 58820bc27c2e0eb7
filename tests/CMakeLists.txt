# One GoogleTest executable per library, discovered by CTest.
include(GoogleTest)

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
# Each discovered test gets CTest labels, by which scripts/test.sh's legs choose their tests:
#   the suite's name (NAME less rvr_ and _tests: common, raycast, ...) and LABELS;
#   slow for the tests SLOW names, fast for every other one (`ctest -L fast`: the inner loop);
#   threads for the tests THREADED names, those that render on several threads (the
#     ThreadSanitizer leg runs them);
#   asan-heavy for the tests ASAN_HEAVY names, too slow under AddressSanitizer (the sanitize
#     leg leaves them out, the release leg runs them).
# Tests are named as GoogleTest filters name them (Suite.Name, * for any run of characters).
# The labels are set when CTest reads the tests that discovery listed, in a file this writes.
function(rvr_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS;SLOW;THREADED;ASAN_HEAVY" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE RVR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${RVR_TEST_TIMEOUT})

  string(REGEX REPLACE "^rvr_(.*)_tests$" "\\1" suite "${name}")
  # Every test is fast or slow; the other labels are added to those they name.
  set(rules "  list(APPEND _labels fast)\n")
  if(ARG_SLOW)
    rvr_test_name_regex(regex ${ARG_SLOW})
    string(CONCAT rules "  if(_test MATCHES [=[${regex}]=])\n    list(APPEND _labels slow)\n"
           "  else()\n    list(APPEND _labels fast)\n  endif()\n")
  endif()
  foreach(keyword_label IN ITEMS THREADED:threads ASAN_HEAVY:asan-heavy)
    string(REPLACE ":" ";" keyword_label "${keyword_label}")
    list(GET keyword_label 0 keyword)
    list(GET keyword_label 1 label)
    if(ARG_${keyword})
      rvr_test_name_regex(regex ${ARG_${keyword}})
      string(APPEND rules "  if(_test MATCHES [=[${regex}]=])\n    list(APPEND _labels ${label})\n"
             "  endif()\n")
    endif()
  endforeach()
  set(labels_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
  file(WRITE "${labels_file}"
       "# CTest labels of ${name}'s tests (tests/CMakeLists.txt, rvr_add_test)\n"
       "foreach(_test IN LISTS ${name}_TESTS)\n  set(_labels ${suite} ${ARG_LABELS})\n${rules}"
       "  set_tests_properties(\"\${_test}\" PROPERTIES LABELS \"\${_labels}\")\nendforeach()\n")
  # after gtest_discover_tests' own file, which adds the tests and lists them in NAME_TESTS
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_file}")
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
