// SPDX-License-Identifier: Apache-2.0
#pragma once
// Small files written by a test, in a fresh folder removed at the end of the test.
#include <filesystem>
#include <string>
#include <vector>

namespace rvr::testing {

class TempFolder {
 public:
  TempFolder();
  ~TempFolder();
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  // Writes `text` to a file in the folder and returns its path.
  std::string write(const std::string& name, const std::string& text) const;
  std::string path(const std::string& name) const { return (root_ / name).string(); }
  // Every file under the folder (temporaries included), relative to it, sorted.
  std::vector<std::string> files() const;

 private:
  std::filesystem::path root_;
};

// The whole of a file's bytes ("" when it cannot be read).
std::string read_file(const std::string& path);

}  // namespace rvr::testing
