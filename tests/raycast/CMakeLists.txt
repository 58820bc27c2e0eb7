# SPDX-License-Identifier: Apache-2.0
# Tests for raycast/: the watertight test, agreement of brute / grid / embree on every
# built-in scene and seeded random views, and the edge cases (near plane, misses, culling).
rvr_add_test(rvr_raycast_tests
  SOURCES test_watertight.cpp test_camera_rays.cpp test_agreement.cpp test_raycast.cpp
    test_pixel_order.cpp
  LIBS rvr_raycast rvr_common embree
  SLOW
    RaycastAgreement.EveryBuiltInSceneSameTriangleIds
    RaycastAgreement.SeededRandomViewsSameTriangleIds
  THREADED RaycastDeterminism.* RaycastEmbree.*
  ASAN_HEAVY
    RaycastAgreement.EveryBuiltInSceneSameTriangleIds
    RaycastAgreement.SeededRandomViewsSameTriangleIds)
