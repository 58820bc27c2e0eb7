// SPDX-License-Identifier: Apache-2.0
#pragma once
// A stream of triangles that is never held whole: a generator or an OBJ read face by face.
// The rasterizer can render from one (its loop is over triangles); a ray caster cannot (its
// acceleration structure needs the whole scene first). That asymmetry is one of the lessons.
//
// Push style, because tinyobjloader's callback API is: the stream calls `consume` once per
// chunk of at most `max_chunk` triangles, in id order. Only one chunk is alive at a time.
#include <cstdint>
#include <functional>
#include <span>

#include "common/scene/scene.h"

namespace rvr {

class TriangleStream {
 public:
  using ChunkConsumer =
      std::function<void(std::span<const Triangle> triangles, std::span<const uint32_t> ids)>;

  virtual ~TriangleStream() = default;
  // Streams every triangle once (it may be called again to stream them again).
  virtual void for_each_chunk(size_t max_chunk, const ChunkConsumer& consume) = 0;
  // Total triangles the stream will produce, if known in advance (0 if not).
  virtual uint64_t size_hint() const { return 0; }
  // Bytes the stream itself holds while streaming (e.g. an OBJ's vertex positions).
  virtual uint64_t resident_bytes() const { return 0; }
};

}  // namespace rvr
