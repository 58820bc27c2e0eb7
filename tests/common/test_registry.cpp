// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "common/render/registry.h"
#include "common/scene/triangle_stream.h"
#include "tests/common/expect_error.h"

namespace rvr {
namespace {

class NullRenderer final : public Renderer {
 public:
  std::string_view name() const override { return "test:null"; }
  void render_into(const Scene&, const RenderSettings& s, Stats& stats,
                   Frame& frame) const override {
    frame.reset(s.width, s.height, s.spp, glm::vec3(0), false, &stats.memory);
  }
};

TEST(RendererRegistry, CreatesByNameAndListsKnownNamesForUnknownOnes) {
  RendererRegistry registry;
  registry.add("test:null", "renders nothing", [] { return std::make_unique<NullRenderer>(); });
  registry.add("test:other", "also nothing", [] { return std::make_unique<NullRenderer>(); });
  EXPECT_EQ(registry.create("test:null")->name(), "test:null");
  EXPECT_TRUE(registry.contains("test:other"));
  EXPECT_EQ(registry.names(), (std::vector<std::string>{"test:null", "test:other"}));
  testing::expect_input_error([&] { registry.create("raycast:magic"); },
                              {"unknown renderer 'raycast:magic'", "test:null, test:other"});
}

TEST(Renderer, ThoseThatCannotStreamSayWhy) {
  NullRenderer r;
  EXPECT_FALSE(r.can_stream());
  Scene s;
  Stats stats;
  class Empty final : public TriangleStream {
    void for_each_chunk(size_t, const ChunkConsumer&) override {}
  } empty;
  testing::expect_input_error([&] { r.render_stream(s, empty, RenderSettings{}, stats); },
                              {"test:null", "cannot render a stream", "acceleration structure"});
}

// The default estimate holds the mesh's arrays and the frame as the ledger books it, the cost
// buffer included when the settings collect it.
TEST(Renderer, DefaultEstimateIsTheMeshAndTheFrame) {
  TriangleMesh mesh;
  mesh.positions.resize(30);
  mesh.normals.resize(30);
  mesh.uvs.resize(30);
  mesh.indices.resize(10);
  mesh.materials.resize(10);
  const uint64_t mesh_arrays =
      mesh.positions.size() * sizeof(glm::vec3) + mesh.normals.size() * sizeof(glm::vec3) +
      mesh.uvs.size() * sizeof(glm::vec2) + mesh.indices.size() * sizeof(glm::uvec3) +
      mesh.materials.size() * sizeof(uint32_t);
  for (const bool collect_cost : {false, true}) {
    RenderSettings s;
    s.width = 33;
    s.height = 17;
    s.spp = 4;
    s.collect_cost = collect_cost;
    const Frame frame =
        Frame::allocate(s.width, s.height, s.spp, glm::vec3(0), collect_cost, nullptr);
    const MemoryEstimate e = NullRenderer().estimate_memory(in_memory_scene({10, 30}), s);
    EXPECT_EQ(e.scene_bytes, mesh_arrays);
    EXPECT_EQ(e.acceleration_bytes, 0u);
    EXPECT_EQ(e.framebuffer_bytes, frame.bytes()) << (collect_cost ? "with cost" : "without");
  }
}

}  // namespace
}  // namespace rvr
