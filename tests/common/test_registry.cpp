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

}  // namespace
}  // namespace rvr
