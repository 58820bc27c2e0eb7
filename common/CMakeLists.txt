# SPDX-License-Identifier: Apache-2.0
# common/: everything both loop orders share, in rooms. Each room is one library and uses
# only the rooms it names below (USES), which sit lower in this list:
#
#   util     errors, options, threads, memory sizes and the ledger, process facts, output files
#   image    image files through OpenImageIO (read, write, sRGB)
#   view     the camera and the sample positions
#   scene    the scene model and its loaders: OBJ, JSON, generators, textures, streams
#   shading  hits and the one shading function, with its batched form
#   frame    frames of samples, and frames as images and files
#   render   the renderer interface, registry, stats and counters, tiles, culling, the budget
#   compare  comparing two frames, and the verdict on them
#
# tests/layering checks both the includes and the objects' symbols against this graph, so a
# room that reaches above itself fails the build's tests, not a reader's eye.

# rvr_room(NAME SOURCES... USES rooms... PUBLIC_LIBS ... PRIVATE_LIBS ...): the library
# rvr_NAME from common/NAME/, linked to the rooms it uses and declared for the layering test
# (rvr_declare_room, in the top CMakeLists.txt).
function(rvr_room name)
  cmake_parse_arguments(ARG "" "" "SOURCES;USES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  list(TRANSFORM ARG_SOURCES PREPEND "${name}/")
  add_library(rvr_${name} ${ARG_SOURCES})
  target_include_directories(rvr_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  set(_rooms "")
  foreach(_used IN LISTS ARG_USES)
    list(APPEND _rooms rvr_${_used})
  endforeach()
  target_link_libraries(rvr_${name} PUBLIC ${_rooms} ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  list(TRANSFORM ARG_USES PREPEND "common/")
  rvr_declare_room(common/${name} rvr_${name} USES ${ARG_USES})
endfunction()

rvr_room(util
  SOURCES clock.cpp error.cpp json_number.cpp json_text.cpp memory_ledger.cpp memory_size.cpp options.cpp
          output_file.cpp parallel.cpp process_memory.cpp stderr_capture.cpp
  PUBLIC_LIBS glm::glm nlohmann_json::nlohmann_json TBB::tbb)
# Every room sits on util, so its one glm setting reaches them all.
target_compile_definitions(rvr_util PUBLIC GLM_FORCE_XYZW_ONLY)

rvr_room(image
  SOURCES gif_file.cpp image_file.cpp image_kind.cpp
  USES util
  PRIVATE_LIBS OpenImageIO::OpenImageIO)

rvr_room(view
  SOURCES camera.cpp samples.cpp
  USES util)

rvr_room(scene
  SOURCES file_size_limit.cpp generators.cpp json_scene.cpp load_warnings.cpp model_paths.cpp obj_loader.cpp
          obj_text.cpp polygon_triangulation.cpp scene.cpp scene_loader.cpp scene_size.cpp
          shading_mode.cpp texture.cpp
  USES util image view
  PRIVATE_LIBS OpenImageIO::OpenImageIO tinyobjloader::tinyobjloader)

rvr_room(shading
  SOURCES shade_batch.cpp shading.cpp
  USES util view scene)
# ShadeBatch's lane loops (common/shading/shade_batch.h) become SIMD only where GCC may
# evaluate both sides of a select, square roots and divisions included: without traps, which
# nothing here enables, IEEE results are the same bits (tests/common/test_shade_batch.cpp
# checks them).
set_source_files_properties(shading/shade_batch.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)

rvr_room(frame
  SOURCES frame.cpp frame_files.cpp
  USES util image view shading
  PRIVATE_LIBS OpenImageIO::OpenImageIO)

rvr_room(render
  SOURCES cost_measure.cpp memory_budget.cpp memory_estimate.cpp registry.cpp renderer.cpp stats.cpp
          tiles.cpp
  USES util view scene frame)

rvr_room(compare
  SOURCES compare.cpp verdict.cpp
  USES util image view scene frame)

# All of common/, for the renderer folders, app/, tests and benchmarks.
add_library(rvr_common INTERFACE)
target_link_libraries(rvr_common INTERFACE rvr_render rvr_compare)
