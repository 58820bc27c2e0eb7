// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: an OBJ file and its MTL, loaded whole (load_scene) and streamed
// (open_scene_stream). The input is the OBJ's text, then a line "#@mtl", then the MTL's,
// which the harness writes as scene.obj and scene.mtl (seeds say "mtllib scene.mtl").
// Bad input may only throw InputError; anything else (a crash, a sanitizer report, another
// exception, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "tests/fuzz/fuzz_folder.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rvr;
  const std::string_view input = fuzz::as_text(data, size);
  constexpr std::string_view kSeparator = "#@mtl\n";
  const size_t split = input.find(kSeparator);
  const std::string_view obj = input.substr(0, split);
  const std::string_view mtl = split == std::string_view::npos
                                   ? std::string_view()
                                   : input.substr(split + kSeparator.size());
  fuzz::write_fuzz_file("scene.mtl", mtl);
  const std::string path = fuzz::write_fuzz_file("scene.obj", obj);
  try {
    (void)load_scene(path);
  } catch (const InputError&) {
  }
  try {
    StreamedScene streamed = open_scene_stream(path);
    streamed.triangles->for_each_chunk(64,
                                       [](std::span<const Triangle>, std::span<const uint32_t>) {});
  } catch (const InputError&) {
  }
  return 0;
}
