// SPDX-License-Identifier: Apache-2.0
#include "common/render/renderer.h"

#include "common/util/error.h"
#include "common/view/samples.h"

namespace rvr {

void check_render_settings(const RenderSettings& settings) {
  check_frame_size(settings.width, settings.height, settings.spp);
  if (settings.threads < 0 || settings.threads > kMaxThreads)
    throw_input_error("--threads must be 0 (every core) to " + std::to_string(kMaxThreads) +
                      ", got " + std::to_string(settings.threads));
}

Camera make_camera(const Scene& scene, const RenderSettings& settings) {
  check_render_settings(settings);
  CameraParams params = scene.camera;
  params.width = settings.width;
  params.height = settings.height;
  return Camera(params);
}

std::string cannot_stream_message(std::string_view renderer) {
  return "renderer '" + std::string(renderer) +
         "' cannot render a stream: ray casting needs the whole scene in memory to build its "
         "acceleration structure (use a raster:* renderer)";
}

const OptionTable& Renderer::options() const {
  static const OptionTable none;
  return none;
}

Frame Renderer::render_stream(const Scene&, TriangleStream&, const RenderSettings&, Stats&) const {
  throw_input_error(cannot_stream_message(name()));
}

MemoryEstimate Renderer::estimate_memory(const EstimatedScene& scene,
                                         const RenderSettings& settings) const {
  return mesh_and_frame_estimate(scene, settings);
}

}  // namespace rvr
