# common/: everything both renderers share (scene, camera, samples, shading, images, stats).
add_library(rvr_common
  camera.cpp
  compare.cpp
  cost_measure.cpp
  error.cpp
  frame.cpp
  generators.cpp
  image_io.cpp
  json_scene.cpp
  json_text.cpp
  model_paths.cpp
  load_warnings.cpp
  memory_budget.cpp
  obj_loader.cpp
  obj_text.cpp
  options.cpp
  output_file.cpp
  parallel.cpp
  polygon_triangulation.cpp
  process_memory.cpp
  registry.cpp
  renderer.cpp
  samples.cpp
  scene.cpp
  scene_loader.cpp
  shade_batch.cpp
  shading.cpp
  stats.cpp
  stderr_capture.cpp
  texture.cpp
  verdict.cpp
)
target_include_directories(rvr_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rvr_common
  PUBLIC glm::glm nlohmann_json::nlohmann_json TBB::tbb
  PRIVATE OpenImageIO::OpenImageIO tinyobjloader::tinyobjloader)
target_compile_definitions(rvr_common PUBLIC GLM_FORCE_XYZW_ONLY)
# ShadeBatch's lane loops (common/shade_batch.h) become SIMD only where GCC may evaluate both
# sides of a select, square roots and divisions included: without traps, which nothing here
# enables, IEEE results are the same bits (tests/common/test_shade_batch.cpp checks them).
set_source_files_properties(shade_batch.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
