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

# rvr_add_test(NAME SOURCES... LIBS ...)
function(rvr_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE RVR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${RVR_TEST_TIMEOUT})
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
