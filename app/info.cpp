// rvr info: what a scene holds, and what each renderer expects to need for it.
#include <iomanip>
#include <iostream>
#include <ostream>

#include "app/commands.h"
#include "app/renderers.h"
#include "app/shared.h"
#include "common/scene_loader.h"
#include "common/shading.h"

namespace rvr {

int run_info(const InfoCommand& c, std::ostream& log) {
  check_render_settings(c.settings);
  const Scene scene = load_scene(c.scene, c.load);
  print_load_warnings(scene, std::cerr);
  const Bounds b = scene.bounds();
  log << "scene      " << c.scene << "\n";
  log << "triangles  " << scene.mesh.triangle_count() << "\n";
  log << "vertices   " << scene.mesh.vertex_count() << "\n";
  log << std::setprecision(6);
  if (!b.empty())
    log << "bounds     (" << b.lo.x << ", " << b.lo.y << ", " << b.lo.z << ") to (" << b.hi.x
        << ", " << b.hi.y << ", " << b.hi.z << ")\n";
  log << "materials  " << scene.materials.size() << ":";
  for (const Material& m : scene.materials) log << " " << m.name;
  log << "\ntextures   " << scene.textures.size() << "\n";
  log << "lights     "
      << (scene.lights.empty() ? std::string("headlight") : std::to_string(scene.lights.size()))
      << "\n";
  const CameraParams& cam = scene.camera;
  log << "camera     eye (" << cam.eye.x << ", " << cam.eye.y << ", " << cam.eye.z << ") target ("
      << cam.target.x << ", " << cam.target.y << ", " << cam.target.z << ") fov "
      << cam.fov_y_degrees << " near " << cam.near << " far " << cam.far << "\n";
  log << "shading    " << to_string(scene.shading) << "\n\n";
  log << "expected memory at " << c.settings.width << "x" << c.settings.height << ", "
      << c.settings.spp << " spp:\n";
  const RendererRegistry registry = all_renderers();
  log << "  " << std::left << std::setw(18) << "renderer" << std::setw(12) << "scene"
      << std::setw(14) << "acceleration" << std::setw(14) << "framebuffers"
      << "total\n";
  for (const std::string& name : registry.names()) {
    const MemoryEstimate e = registry.create(name)->estimate_memory(
        scene.mesh.triangle_count(), scene.mesh.vertex_count(), c.settings);
    log << "  " << std::setw(18) << name << std::setw(12) << megabytes(int64_t(e.scene_bytes))
        << std::setw(14) << megabytes(int64_t(e.acceleration_bytes)) << std::setw(14)
        << megabytes(int64_t(e.framebuffer_bytes)) << megabytes(int64_t(e.total())) << "\n";
  }
  return 0;
}

}  // namespace rvr
