#include "tests/equivalence/snapped_colour.h"

#include <algorithm>
#include <cstdlib>

#include "common/image_io.h"
#include "common/samples.h"
#include "tests/common/exact_hit.h"

namespace rvr::equivalence {
namespace {

int largest_difference(glm::vec3 a, glm::vec3 b) {
  int d = 0;
  for (int k = 0; k < 3; ++k)
    d = std::max(d, std::abs(int(linear_to_srgb8(a[k])) - int(linear_to_srgb8(b[k]))));
  return d;
}

}  // namespace

SnappedColour snapped_colour(const Frame& reference, const Frame& other, const Scene& scene,
                             const Camera& camera, ShadingMode mode, int limit) {
  SnappedColour s;
  const ShadingContext context = make_shading_context(scene, camera, mode);
  const auto pattern = sample_pattern_sixteenths(reference.spp);
  for (size_t i = 0; i < reference.sample_count(); ++i) {
    const uint32_t id = reference.triangle[i];
    if (id == kNoTriangle || id != other.triangle[i]) continue;
    ++s.id_equal;
    const int d = largest_difference(reference.color[i], other.color[i]);
    s.largest = std::max(s.largest, d);
    if (d <= limit) {
      s.largest_besides = std::max(s.largest_besides, d);
      continue;
    }
    // Which of the two is off: shade() of the exact hit at this sample decides.
    const size_t pixel = i / size_t(reference.spp);
    const glm::vec2 at =
        sample_position(int(pixel % size_t(reference.width)), int(pixel / size_t(reference.width)),
                        pattern[i % size_t(reference.spp)]);
    const Triangle t = scene.mesh.triangle(id);
    const auto hit = testing::exact_hit(camera, t, id, glm::dvec2(at));
    if (hit) {
      const glm::vec3 exact = shade(context, t, *hit);
      const int other_off = largest_difference(other.color[i], exact);
      if (other_off <= limit && largest_difference(reference.color[i], exact) > other_off) {
        ++s.reference_snapped;
        continue;
      }
    }
    s.largest_besides = std::max(s.largest_besides, d);
  }
  return s;
}

}  // namespace rvr::equivalence
