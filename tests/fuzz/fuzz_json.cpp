// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: a JSON scene file (docs/scene-format.md), loaded with load_scene. The
// harness writes it as scene.json beside a one-triangle tri.obj, which seeds may name as a
// mesh source. Bad input may only throw InputError; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "tests/fuzz/fuzz_folder.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rvr;
  static const std::string triangle =
      fuzz::write_fuzz_file("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string path = fuzz::write_fuzz_file("scene.json", fuzz::as_text(data, size));
  try {
    (void)load_scene(path);
  } catch (const InputError&) {
  }
  return 0;
}
