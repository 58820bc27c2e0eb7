#pragma once
// A stream of triangles that is never held whole: a generator or an OBJ read face by face.
// The rasterizer can render from one (its loop is over triangles); a ray caster cannot (its
// acceleration structure needs the whole scene first). That asymmetry is one of the lessons.
#include <cstdint>
#include <span>

#include "common/scene.h"

namespace rvr {

class TriangleStream {
 public:
  virtual ~TriangleStream() = default;
  // Fills up to out.size() triangles, in id order starting where the last call stopped, and
  // writes their global ids to ids. Returns how many were written; 0 means the end.
  virtual size_t read(std::span<Triangle> out, std::span<uint32_t> ids) = 0;
  // Total triangles the stream will produce, if known in advance (0 if not).
  virtual uint64_t size_hint() const { return 0; }
};

}  // namespace rvr
