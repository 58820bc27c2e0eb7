// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: a generator URI's parameters ("gen:" + the input). A URI that parses
// must give a generator whose triangles index its vertices and whose positions and normals
// are finite; small ones are generated whole (generate_scene validates the mesh) and
// streamed. Bad input may only throw InputError; anything else is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <glm/glm.hpp>
#include <string>

#include "common/scene/generators.h"
#include "common/util/error.h"
#include "tests/fuzz/fuzz_folder.h"

namespace {

// The generator's promise for one triangle, checked without a mesh.
void check_triangle(const rvr::Generator& g, uint64_t t) {
  const glm::uvec3 tri = g.triangle(t);
  for (int k = 0; k < 3; ++k) {
    if (tri[k] >= g.vertex_count()) std::abort();
    const glm::vec3 p = g.position(tri[k]), n = g.normal(tri[k]);
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(p[a]) || !std::isfinite(n[a])) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rvr;
  // The most triangles generated whole per input: keeps each run fast and small.
  constexpr uint64_t kGenerateWhole = 20000;
  const std::string uri = "gen:" + std::string(fuzz::as_text(data, size));
  try {
    const std::unique_ptr<Generator> g = make_generator(uri);
    const uint64_t n = g->triangle_count();
    if (n == 0 || n > kMaxGeneratedTriangles + kMaxGeneratedTriangles / 10) std::abort();
    for (uint64_t t : {uint64_t(0), n / 2, n - 1}) check_triangle(*g, t);
    if (n <= kGenerateWhole) {
      (void)generate_scene(*g, uri);
      const std::unique_ptr<TriangleStream> stream = stream_generator(make_generator(uri));
      uint64_t streamed = 0;
      stream->for_each_chunk(4096, [&](std::span<const Triangle> tris, std::span<const uint32_t>) {
        streamed += tris.size();
      });
      if (streamed != n) std::abort();
    }
  } catch (const InputError&) {
  }
  return 0;
}
