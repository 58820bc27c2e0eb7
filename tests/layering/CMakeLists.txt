# SPDX-License-Identifier: Apache-2.0
# The layering of the rooms of common/ and app/ and of the renderer folders (rvr_declare_room
# in the top CMakeLists.txt), checked on the sources and on each room's library.
get_property(_declared GLOBAL PROPERTY RVR_ROOMS)
set(_rooms "")
set(_libraries "")
set(_targets "")
foreach(_entry IN LISTS _declared)
  string(REGEX MATCH "^([^=]+)=([^:]+):(.*)$" _ "${_entry}")
  list(APPEND _rooms "${CMAKE_MATCH_1}:${CMAKE_MATCH_3}")
  list(APPEND _libraries "${CMAKE_MATCH_1}=$<TARGET_FILE:${CMAKE_MATCH_2}>")
  list(APPEND _targets "${CMAKE_MATCH_2}")
endforeach()
list(JOIN _rooms "\;" _rooms_text)
list(JOIN _libraries "\;" _libraries_text)
rvr_add_test(rvr_layering_tests
  SOURCES test_layering.cpp layering_check.cpp
  LIBS rvr_common)
target_compile_definitions(rvr_layering_tests PRIVATE
  "RVR_ROOMS=\"${_rooms_text}\"" "RVR_ROOM_LIBRARIES=\"${_libraries_text}\"")
target_include_directories(rvr_layering_tests PRIVATE ${PROJECT_SOURCE_DIR})
# The test reads every room's archive, so it is built after all of them, linked or not.
add_dependencies(rvr_layering_tests ${_targets})
