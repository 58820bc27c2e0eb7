// SPDX-License-Identifier: Apache-2.0
#include "tests/fuzz/fuzz_folder.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace rvr::fuzz {

namespace {
struct Folder {
  std::string path;
  Folder() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/rvr-fuzz-XXXXXX";
    if (!mkdtemp(pattern.data())) {
      std::perror("rvr fuzz: mkdtemp");
      std::abort();
    }
    path = pattern;
  }
  ~Folder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};
}  // namespace

const std::string& fuzz_folder() {
  static const Folder folder;
  return folder.path;
}

std::string write_fuzz_file(std::string_view name, std::string_view bytes) {
  const std::string path = fuzz_folder() + "/" + std::string(name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  out.close();
  if (!out) {
    std::perror(("rvr fuzz: writing " + path).c_str());
    std::abort();
  }
  return path;
}

}  // namespace rvr::fuzz
