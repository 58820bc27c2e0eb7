// SPDX-License-Identifier: Apache-2.0
// The rooms of common/ and the renderer folders keep their layering (tests/layering/
// layering_check.h), in the sources and in the built libraries.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/layering/layering_check.h"

namespace rvr::layering {
namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, separator);)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

RoomGraph built_graph() { return parse_room_graph(split(RVR_ROOMS, ';')); }

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

std::vector<SourceFile> project_sources() {
  namespace fs = std::filesystem;
  const fs::path root = RVR_SOURCE_DIR;
  std::vector<SourceFile> files;
  for (const char* folder : {"common", "app", "raycast", "raster", "gl"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
      std::ifstream in(entry.path());
      std::stringstream text;
      text << in.rdbuf();
      files.push_back({fs::relative(entry.path(), root).generic_string(), text.str()});
    }
  }
  return files;
}

// `nm -P` of an archive: strong definitions (T, D, B, R) and undefined symbols (U). Weak and
// unique definitions (inline functions, templates) are left out: every room that uses one
// defines its own copy.
RoomSymbols read_symbols(const std::string& archive) {
  RoomSymbols symbols;
  std::FILE* pipe = popen(("nm -P '" + archive + "' 2>/dev/null").c_str(), "r");
  EXPECT_NE(pipe, nullptr) << "cannot run nm on " << archive;
  if (!pipe) return symbols;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) {
    std::stringstream line(buffer);
    std::string name, type;
    if (!(line >> name >> type) || type.size() != 1) continue;
    const char t = type[0];
    if (t == 'U')
      symbols.undefined.insert(name);
    else if (t == 'T' || t == 'D' || t == 'B' || t == 'R')
      symbols.defined.insert(name);
  }
  EXPECT_EQ(pclose(pipe), 0) << "nm failed on " << archive;
  for (const std::string& name : symbols.defined) symbols.undefined.erase(name);
  return symbols;
}

TEST(Layering, TheRoomGraphHasNoCycleAndNamesOnlyRooms) {
  const RoomGraph graph = built_graph();
  ASSERT_GE(graph.size(), 2u);
  for (const auto& [room, uses] : graph)
    for (const std::string& used : uses) {
      EXPECT_TRUE(graph.count(used)) << room << " uses " << used << ", which is no room";
      EXPECT_FALSE(reachable(graph, used).count(room))
          << room << " and " << used << " form a cycle";
    }
}

TEST(Layering, EachSourceIncludesOnlyWhatItsRoomUses) {
  const std::vector<SourceFile> files = project_sources();
  ASSERT_GT(files.size(), 50u);
  EXPECT_EQ(joined(include_violations(built_graph(), files)), "");
}

TEST(Layering, EachRoomLibraryNeedsOnlySymbolsOfTheRoomsItUses) {
  std::map<std::string, RoomSymbols> symbols;
  for (const std::string& entry : split(RVR_ROOM_LIBRARIES, ';')) {
    const size_t eq = entry.find('=');
    symbols[entry.substr(0, eq)] = read_symbols(entry.substr(eq + 1));
  }
  ASSERT_EQ(symbols.size(), built_graph().size());
  for (const auto& [room, table] : symbols) EXPECT_FALSE(table.defined.empty()) << room;
  EXPECT_EQ(joined(symbol_violations(built_graph(), symbols)), "");
}

// The checks can fail: each finds a break of the rule made on purpose.
TEST(Layering, AnUpwardIncludeIsFound) {
  const RoomGraph graph =
      parse_room_graph({"common/util:", "common/scene:common/util", "common/render:common/scene",
                        "app/cli:", "app/commands:app/cli"});
  const std::vector<std::string> found = include_violations(
      graph,
      {{"common/scene/a.cpp", "#include \"common/util/e.h\"\n#include \"common/render/r.h\"\n"},
       {"common/render/b.cpp", "#include \"common/util/e.h\"\n"},
       {"common/util/c.cpp", "  #  include \"raster/x.h\"\n"},
       {"raster/d.cpp", "#include \"raycast/y.h\"\n#include \"common/render/r.h\"\n"},
       {"app/cli/e.cpp", "#include \"common/render/r.h\"\n#include \"app/commands/f.h\"\n"},
       {"app/commands/f.cpp", "#include \"app/cli/e.h\"\n#include \"raster/x.h\"\n"}});
  ASSERT_EQ(found.size(), 4u) << joined(found);
  EXPECT_EQ(found[0],
            "common/scene/a.cpp includes common/render/r.h: common/scene does not use "
            "common/render");
  EXPECT_EQ(found[1], "common/util/c.cpp includes raster/x.h: common/ uses nothing outside it");
  EXPECT_EQ(found[2], "raster/d.cpp includes raycast/y.h: no renderer folder includes another");
  EXPECT_EQ(found[3], "app/cli/e.cpp includes app/commands/f.h: app/cli does not use app/commands");
}

TEST(Layering, AnUpwardSymbolIsFound) {
  const RoomGraph graph = parse_room_graph(
      {"common/util:", "common/scene:common/util", "common/render:common/scene", "app/cli:"});
  std::map<std::string, RoomSymbols> symbols;
  symbols["common/util"] = {{"_Z4failv"}, {"_Z6renderv", "memcpy"}};
  symbols["common/scene"] = {{"_Z4loadv"}, {"_Z4failv"}};
  symbols["common/render"] = {{"_Z6renderv"}, {"_Z4loadv", "_Z4failv"}};
  symbols["app/cli"] = {{"_Z4mainv"}, {"_Z6renderv"}};  // app/ may use all of common/
  const std::vector<std::string> found = symbol_violations(graph, symbols);
  ASSERT_EQ(found.size(), 1u) << joined(found);
  EXPECT_EQ(found[0],
            "common/util needs _Z6renderv, which only common/render defines: "
            "common/util does not use common/render");
}

}  // namespace
}  // namespace rvr::layering
