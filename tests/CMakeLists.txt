# One GoogleTest executable per library, discovered by CTest.
include(GoogleTest)

# rvr_add_test(NAME SOURCES... LIBS ...)
function(rvr_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE RVR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(common)
add_subdirectory(raycast)
add_subdirectory(raster)
add_subdirectory(app)
add_subdirectory(equivalence)
add_subdirectory(viz)
