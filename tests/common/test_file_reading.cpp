// SPDX-License-Identifier: Apache-2.0
// Reading a model file as it streams by: a file that is not text fails at its first bad byte
// without being read whole, and a file larger than the load's limit (the memory budget, from
// the command) is refused by its size before a byte of it is read. The large files are
// sparse (truncate), so the tests stay fast and take no room on disk.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/scene/obj_text.h"
#include "common/scene/scene_loader.h"
#include "common/util/process_memory.h"
#include "tests/common/expect_error.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

constexpr uint64_t kMiB = uint64_t(1) << 20, kGiB = uint64_t(1) << 30;

// `bytes` zero bytes, sparse: the file system stores none of them.
std::string sparse_file(const testing::TempFolder& dir, const std::string& name, uint64_t bytes) {
  const std::string path = dir.write(name, "");
  std::filesystem::resize_file(path, bytes);
  return path;
}

TEST(FileReading, ZeroBytesFailAtTheFirstWithoutReadingTheRest) {
  const testing::TempFolder dir;
  const std::string path = sparse_file(dir, "zeros.obj", 2 * kGiB);
  const int64_t peak_before = process_peak_rss_bytes();
  testing::expect_input_error([&] { validate_obj_text(path); },
                              {"zeros.obj:1: byte 0x00 is not text: this is not an OBJ file"});
  testing::expect_input_error([&] { load_scene(path); }, {"zeros.obj:1: byte 0x00 is not text"});
  // one block read, not the file: the process holds no more than a few MiB beside it
  EXPECT_LT(process_peak_rss_bytes() - peak_before, int64_t(16 * kMiB));
}

// A bad byte after good lines fails on its own line, read block by block.
TEST(FileReading, ABadByteFailsOnItsLine) {
  const testing::TempFolder dir;
  std::string text;
  for (int i = 0; i < 20000; ++i) text += "v 0 0 0\n";  // more than one block
  const std::string path = dir.write("late.obj", text + "v 1 1 \x01\n");
  testing::expect_input_error([&] { validate_obj_text(path); },
                              {"late.obj:20001: byte 0x01 is not text"});
}

TEST(FileReading, FilesOverTheLimitAreRefusedBeforeReading) {
  const testing::TempFolder dir;
  const std::string obj = sparse_file(dir, "big.obj", 2 * kGiB);
  LoadOptions options;
  options.max_file_bytes = kGiB;
  options.max_file_why = "the memory budget of 1.0 GiB (--max-memory)";
  const std::string refused =
      "big.obj: the file is 2.0 GiB, more than the memory budget of 1.0 GiB (--max-memory)";
  testing::expect_input_error([&] { load_scene(obj, options); }, {refused});
  testing::expect_input_error([&] { open_scene_stream(obj, options); }, {refused});
  // a JSON scene's meshes too, and the JSON file itself
  const std::string json = dir.write("scene.json", "{\"meshes\": [{\"source\": \"big.obj\"}]}\n");
  testing::expect_input_error([&] { load_scene(json, options); }, {refused});
  options.max_file_bytes = 8;
  testing::expect_input_error([&] { load_scene(json, options); },
                              {"scene.json: the file is", "more than the memory budget"});
  // a file within the limit loads
  options.max_file_bytes = kMiB;
  EXPECT_EQ(load_scene(dir.write("one.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), options)
                .mesh.triangle_count(),
            1u);
}

}  // namespace
}  // namespace rvr
