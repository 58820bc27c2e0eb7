// SPDX-License-Identifier: Apache-2.0
// No scene of ours reads, and no test, benchmark or script names, a file that a slim system
// lacks. Slim container images tell dpkg not to unpack some folders of /usr/share
// (path-exclude lines in /etc/dpkg/dpkg.cfg.d/), or delete them after installing: there a
// package is installed and its files in those folders are not. embree-tools' Cornell box lay
// among its docs; our scenes live in scenes/, and installed data must come from
// folders that stay.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "common/scene/scene_loader.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

namespace fs = std::filesystem;
using testing::TempFolder;

// The folders of /usr/share that slim and minimized images drop: docs, man and info pages and
// locales, groff's and the package checkers' (lintian, linda) files.
constexpr const char* kShare = "/usr/share/";
const std::vector<std::string> kSlimExcluded = {"doc",     "groff",  "info", "linda",
                                                "lintian", "locale", "man"};

// The excluded folder `path` lies in (as written, or once its links are followed), or "".
std::string slim_excluded_folder(const fs::path& path) {
  for (const fs::path& p : {path.lexically_normal(), fs::weakly_canonical(path)})
    for (const std::string& name : kSlimExcluded) {
      const std::string folder = kShare + name, s = p.string();
      if (s == folder || s.starts_with(folder + "/")) return folder;
    }
  return "";
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::vector<std::string>> words_per_line(const fs::path& path) {
  std::vector<std::vector<std::string>> lines;
  std::istringstream text(read_text(path));
  for (std::string line; std::getline(text, line);) {
    std::istringstream words(line);
    lines.emplace_back();
    for (std::string w; words >> w;) lines.back().push_back(w);
  }
  return lines;
}

fs::path resolve(const fs::path& folder, const std::string& name) {
  const fs::path p(name);
  return (p.is_relative() ? folder / p : p).lexically_normal();
}

// Every file that loading `scene` reads, following the loaders' rules (docs/scene-format.md):
// a JSON file's mesh sources (relative to its folder, gen: URIs read nothing), an OBJ's
// mtllib files and the map_Kd textures of those (both relative to the OBJ's folder).
std::vector<fs::path> files_read_by(const fs::path& scene) {
  std::vector<fs::path> files = {scene};
  std::vector<fs::path> objs;
  if (scene.extension() == ".json") {
    const nlohmann::json json = nlohmann::json::parse(read_text(scene));
    for (const auto& mesh : json.at("meshes")) {
      const std::string source = mesh.at("source").get<std::string>();
      if (source.starts_with("gen:")) continue;
      objs.push_back(resolve(scene.parent_path(), source));
      files.push_back(objs.back());
    }
  } else {
    objs.push_back(scene);
  }
  for (const fs::path& obj : objs)
    for (const auto& line : words_per_line(obj)) {
      if (line.empty() || line[0] != "mtllib") continue;
      for (size_t i = 1; i < line.size(); ++i) {
        const fs::path mtl = resolve(obj.parent_path(), line[i]);
        files.push_back(mtl);
        for (const auto& m : words_per_line(mtl))
          if (m.size() >= 2 && m[0] == "map_Kd")  // options first, the file name last
            files.push_back(resolve(obj.parent_path(), m.back()));
      }
    }
  return files;
}

std::vector<fs::path> scene_files() {
  std::vector<fs::path> scenes;
  for (const auto& entry : fs::directory_iterator(fs::path(RVR_SOURCE_DIR) / "scenes"))
    if (entry.path().extension() == ".json" || entry.path().extension() == ".obj")
      scenes.push_back(entry.path());
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

TEST(SceneFiles, OursReadOnlyFilesThatSlimImagesKeep) {
  const std::vector<fs::path> scenes = scene_files();
  ASSERT_FALSE(scenes.empty());
  for (const fs::path& scene : scenes) {
    SCOPED_TRACE(scene.string());
    for (const fs::path& file : files_read_by(scene)) {
      EXPECT_EQ(slim_excluded_folder(file), "")
          << file << ": slim images exclude this folder from every package they install";
      EXPECT_TRUE(fs::is_regular_file(file)) << file << " missing: run scripts/setup.sh";
    }
    EXPECT_NO_THROW(load_scene(scene.string()));
  }
}

// The check above follows a JSON file to its OBJ, the OBJ's MTL and the MTL's texture, and
// names a file in an excluded folder at any step.
TEST(SceneFiles, TheCheckFollowsEveryFileASceneReads) {
  const TempFolder folder;
  const std::string png = std::string(kShare) + "doc/somepackage/texture.png";
  folder.write("a.mtl", "newmtl m\nKd 1 1 1\nmap_Kd -s 1 1 1 " + png + "\n");
  folder.write("a.obj", "mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n");
  const std::string scene =
      folder.write("a.json", R"({"meshes": [{"source": "a.obj"}, {"source": "gen:sphere"}]})");
  const std::vector<fs::path> files = files_read_by(scene);
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[1], fs::path(folder.path("a.obj")));
  EXPECT_EQ(files[2], fs::path(folder.path("a.mtl")));
  EXPECT_EQ(files[3], fs::path(png));
  EXPECT_EQ(slim_excluded_folder(files[3]), std::string(kShare) + "doc");
  EXPECT_EQ(slim_excluded_folder(std::string(kShare) + "man"), std::string(kShare) + "man");
  EXPECT_EQ(slim_excluded_folder(std::string(kShare) + "glmark2/models/bunny.obj"), "");
  EXPECT_EQ(slim_excluded_folder(std::string(kShare) + "documents/x.obj"), "");
}

// Paths under /usr/share that the code, the scripts and the scenes name (the tests' and the
// benchmarks' installed meshes, the demo's): none in an excluded folder.
TEST(SceneFiles, NoSourceNamesAPathSlimImagesExclude) {
  const fs::path root(RVR_SOURCE_DIR);
  size_t files = 0, paths = 0;
  for (const char* dir :
       {".ci", "app", "bench", "common", "raster", "raycast", "scenes", "scripts", "tests"}) {
    if (!fs::is_directory(root / dir)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / dir)) {
      if (!entry.is_regular_file() || entry.file_size() > (4u << 20)) continue;
      ++files;
      const std::string text = read_text(entry.path());
      for (size_t at = text.find(kShare); at != std::string::npos; at = text.find(kShare, at + 1)) {
        size_t end = at;
        while (end < text.size() &&
               (std::isalnum(static_cast<unsigned char>(text[end])) ||
                std::string_view("/._+-*").find(text[end]) != std::string_view::npos))
          ++end;
        const std::string path = text.substr(at, end - at);
        ++paths;
        EXPECT_EQ(slim_excluded_folder(path), "")
            << entry.path() << " names " << path << ", which slim images do not install";
      }
    }
  }
  EXPECT_GT(files, 100u) << "the source tree was not found at " << root;
  EXPECT_GT(paths, 0u) << "no installed path found: the scan reads nothing";
}

}  // namespace
}  // namespace rvr
