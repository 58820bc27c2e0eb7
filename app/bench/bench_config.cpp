// SPDX-License-Identifier: Apache-2.0
#include "app/bench/bench_config.h"

#include <cctype>
#include <string_view>

#include "common/util/error.h"

namespace rvr {

namespace {

constexpr std::string_view kDeferredSuffix = "+deferred";

}  // namespace

// The fields of "rvr_config", each under its own name.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(BenchConfig, group, axis, family, renderer, deferred, n, scene,
                                   width, height, spp, processes, frames, warmup, stream)

void check_repeats(const Repeats& r, const std::string& where) {
  auto check = [&](const char* what, int value, int lowest) {
    if (value < lowest || value > 1000)
      throw_input_error(where + ": \"" + what + "\" must be " + std::to_string(lowest) +
                        " to 1000, got " + std::to_string(value));
  };
  check("processes", r.processes, 1);
  check("frames", r.frames, 1);
  check("warmup", r.warmup, 0);
}

BenchConfig::BenchConfig(const BenchGroup& g, const std::string& renderer_label, uint64_t n_,
                         int width_, int height_, int spp_)
    : group(g.name),
      axis(g.axis),
      family(g.family),
      renderer(renderer_of_label(renderer_label)),
      deferred(renderer_label.ends_with(kDeferredSuffix)),
      n(n_),
      scene(expand_scene(g.family, n_)),
      width(width_),
      height(height_),
      spp(spp_),
      processes(g.repeats.processes),
      frames(g.repeats.frames),
      warmup(g.repeats.warmup),
      stream(g.stream) {}

std::string BenchConfig::renderer_label() const {
  return deferred ? renderer + std::string(kDeferredSuffix) : renderer;
}

std::string BenchConfig::size_text() const {
  return std::to_string(width) + "x" + std::to_string(height);
}

std::string BenchConfig::name() const {
  return group + "/" + renderer_label() + "/" + scene + "/" + size_text() +
         "/spp:" + std::to_string(spp) + (stream ? "/stream" : "");
}

std::string BenchConfig::pair_key() const {
  return group + "/" + scene + "/" + size_text() + "/spp:" + std::to_string(spp) +
         (stream ? "/stream" : "");
}

std::string BenchConfig::file_stem() const {
  std::string s = name();
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '.') c = '_';
  return s;
}

bool BenchConfig::renders_the_same_as(const BenchConfig& o) const {
  return scene == o.scene && renderer == o.renderer && deferred == o.deferred && width == o.width &&
         height == o.height && spp == o.spp && stream == o.stream;
}

nlohmann::json BenchConfig::to_json() const { return *this; }

BenchConfig BenchConfig::from_json(const nlohmann::json& j) {
  try {
    return j.get<BenchConfig>();
  } catch (const nlohmann::json::exception& e) {
    throw_input_error(std::string("a benchmark configuration: ") + e.what());
  }
}

std::string renderer_of_label(const std::string& label) {
  return label.ends_with(kDeferredSuffix) ? label.substr(0, label.size() - kDeferredSuffix.size())
                                          : label;
}

std::string expand_scene(const std::string& family, uint64_t n) {
  std::string scene = family;
  const std::string key = "{n}";
  for (size_t at = scene.find(key); at != std::string::npos; at = scene.find(key, at))
    scene.replace(at, key.size(), std::to_string(n));
  return scene;
}

}  // namespace rvr
