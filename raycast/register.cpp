#include "raycast/register.h"

#include <memory>

#include "raycast/brute.h"

namespace rvr::raycast {

void register_renderers(RendererRegistry& registry) {
  registry.add("raycast:brute",
               "ray casting, every triangle per ray (watertight test; the teaching path)",
               [] { return std::make_unique<BruteRenderer>(); });
}

}  // namespace rvr::raycast
