# The layering of common/'s rooms and the renderer folders (common/CMakeLists.txt), checked on
# the sources and on each room's library.
get_property(_rooms GLOBAL PROPERTY RVR_ROOMS)
set(_libraries "")
foreach(_entry IN LISTS _rooms)
  string(REGEX REPLACE ":.*" "" _room "${_entry}")
  list(APPEND _libraries "${_room}=$<TARGET_FILE:rvr_${_room}>")
endforeach()
list(JOIN _rooms "\;" _rooms_text)
list(JOIN _libraries "\;" _libraries_text)
rvr_add_test(rvr_layering_tests
  SOURCES test_layering.cpp layering_check.cpp
  LIBS rvr_common)
target_compile_definitions(rvr_layering_tests PRIVATE
  "RVR_ROOMS=\"${_rooms_text}\"" "RVR_ROOM_LIBRARIES=\"${_libraries_text}\"")
target_include_directories(rvr_layering_tests PRIVATE ${PROJECT_SOURCE_DIR})
