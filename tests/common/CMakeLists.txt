rvr_add_test(rvr_common_tests
  SOURCES
    test_camera.cpp
    test_compare.cpp
    test_culling.cpp
    test_frame.cpp
    test_generators.cpp
    test_image_io.cpp
    test_json_scene.cpp
    test_obj_loader.cpp
    test_registry.cpp
    test_samples.cpp
    test_shade_batch.cpp
    test_shading.cpp
    test_stats.cpp
    test_streaming_copy.cpp
    temp_files.cpp
  LIBS rvr_common)
