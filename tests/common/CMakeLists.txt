# SPDX-License-Identifier: Apache-2.0
rvr_add_test(rvr_common_tests
  SOURCES
    test_camera.cpp
    test_file_reading.cpp
    test_compare.cpp
    test_culling.cpp
    test_frame.cpp
    test_generators.cpp
    test_gif_file.cpp
    test_image_file.cpp
    test_json_number.cpp
    test_json_scene.cpp
    test_keep_heap.cpp
    test_obj_loader.cpp
    test_obj_quirks.cpp
    test_options.cpp
    test_polygon_triangulation.cpp
    test_output_file.cpp
    test_process_memory.cpp
    test_registry.cpp
    test_samples.cpp
    test_scene_files.cpp
    test_shade_batch.cpp
    test_shading.cpp
    test_specular_power.cpp
    test_stats.cpp
    test_streaming_copy.cpp
    small_filesystem.cpp
    test_verdict.cpp
    temp_files.cpp
  LIBS rvr_common OpenImageIO::OpenImageIO
  THREADED MemoryLedger.IsSafeFromManyThreads)
