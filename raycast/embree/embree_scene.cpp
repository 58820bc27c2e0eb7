// SPDX-License-Identifier: Apache-2.0
#include "raycast/embree/embree_scene.h"

#include <cstring>

#include "common/util/error.h"
#include "common/util/parallel.h"
#include "common/util/tsan_handoff.h"

namespace rvr::raycast {

namespace {

// The device's one error callback: records the first error; never throws (it is called from
// inside Embree, possibly on a build thread).
void on_embree_error(void* user, RTCError code, const char* message) {
  const TsanForeignTask task;
  auto* state = static_cast<EmbreeErrorState*>(user);
  std::lock_guard lock(state->mutex);
  if (state->code != RTC_ERROR_NONE) return;
  state->code = code;
  state->message = message ? message : "";
}

// Every allocation (bytes > 0) and release (bytes < 0) of the device, into the ledger.
bool on_embree_memory(void* user, ssize_t bytes, bool /*post*/) {
  const TsanForeignTask task;
  if (user) static_cast<MemoryLedger*>(user)->add(MemoryCategory::AccelerationStructure, bytes);
  return true;  // never refuse: the ledger measures, it does not limit
}

[[noreturn]] void throw_embree(RTCError code, std::string_view message, std::string_view during) {
  std::string text = "embree: " + std::string(to_string(code)) + " while " + std::string(during);
  if (!message.empty()) text += ": " + std::string(message);
  // Running out of memory is the input's fault (a scene too large), not a bug.
  if (code == RTC_ERROR_OUT_OF_MEMORY) throw InputError(text + " (the scene is too large)");
  throw EmbreeError(text);
}

}  // namespace

std::string_view to_string(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE: return "no error";
    case RTC_ERROR_UNKNOWN: return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
  }
  return "unrecognised error";
}

RTCBuildQuality parse_build_quality(std::string_view name) {
  if (name == "low") return RTC_BUILD_QUALITY_LOW;
  if (name == "medium") return RTC_BUILD_QUALITY_MEDIUM;
  if (name == "high") return RTC_BUILD_QUALITY_HIGH;
  throw_input_error("raycast:embree: quality '" + std::string(name) +
                    "' is not valid; choose one of: low, medium, high");
}

EmbreeScene::EmbreeScene(const TriangleMesh& mesh, const std::vector<uint32_t>& triangles,
                         RTCBuildQuality quality, int threads, MemoryLedger* ledger)
    : triangle_count_(triangles.size()) {
  try {
    build(mesh, triangles, quality, threads, ledger);
  } catch (...) {
    // The destructor does not run for a half-built object: release here.
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
    throw;
  }
}

void EmbreeScene::build(const TriangleMesh& mesh, const std::vector<uint32_t>& triangles,
                        RTCBuildQuality quality, int threads, MemoryLedger* ledger) {
  // Step 1: the device, with its error callback and memory monitor. Embree picks the widest
  // ISA the CPU has (AVX-512 here); no "threads=" config, because that would set a process-wide
  // TBB limit; the build's thread count comes from the arena in step 4.
  device_ = rtcNewDevice("verbose=0");
  if (!device_) throw_embree(rtcGetDeviceError(nullptr), "", "creating the device");
  rtcSetDeviceErrorFunction(device_, on_embree_error, &errors_);
  rtcSetDeviceMemoryMonitorFunction(device_, on_embree_memory, ledger);
  packet_width_ = rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)  ? 16
                  : rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED) ? 8
                                                                                             : 4;

  // Step 2: a robust (watertight) scene.
  scene_ = rtcNewScene(device_);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, quality);

  // Step 3: one triangle geometry. Vertices and indices are copied into Embree's own buffers,
  // which Embree pads for its 16-byte loads, so the monitor sees all the memory ray casting
  // adds; kept ids are remapped to the mesh's global ids through ids_ when some are culled.
  if (!triangles.empty()) {
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(geometry, quality);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), mesh.vertex_count()));
    auto* indices = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), triangles.size()));
    throw_if_error("allocating the geometry buffers");
    std::memcpy(vertices, mesh.positions.data(), mesh.vertex_count() * sizeof(glm::vec3));
    for (size_t i = 0; i < triangles.size(); ++i) {
      const glm::uvec3 v = mesh.indices[triangles[i]];
      indices[3 * i + 0] = v[0];
      indices[3 * i + 1] = v[1];
      indices[3 * i + 2] = v[2];
    }
    if (triangles.size() != mesh.triangle_count()) ids_ = triangles;
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
  }

  // Step 4: the BVH build, on exactly `threads` threads.
  // (the callbacks above run on Embree's threads, which TSan cannot see start or end)
  run_with_threads(threads, [&] {
    tsan_fork();
    rtcCommitScene(scene_);
    tsan_join();
  });
  throw_if_error("building the BVH");
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

void EmbreeScene::throw_if_error(std::string_view during) const {
  RTCError code;
  std::string message;
  {
    std::lock_guard lock(errors_.mutex);
    code = errors_.code;
    message = errors_.message;
    errors_.code = RTC_ERROR_NONE;
    errors_.message.clear();
  }
  if (code != RTC_ERROR_NONE) throw_embree(code, message, during);
}

}  // namespace rvr::raycast
