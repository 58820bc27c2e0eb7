// SPDX-License-Identifier: Apache-2.0
#pragma once
// The layering rule of the rooms (rvr_declare_room in the top CMakeLists.txt): a room of
// common/ or app/ uses only the rooms of its folder that it names, and through them the rooms
// below; common/ uses nothing outside it; the renderer folders use common/, never each other.
// Checked two ways, on what the compiler and the linker see: the includes of every source
// file, and the symbols each room's library needs from the others.
#include <map>
#include <set>
#include <string>
#include <vector>

namespace rvr::layering {

// Room -> the rooms it names in USES, each by its folder ("common/scene", "app/cli").
using RoomGraph = std::map<std::string, std::set<std::string>>;

// "common/util:" "common/image:common/util" "app/commands:app/cli" (RVR_ROOMS's rooms).
RoomGraph parse_room_graph(const std::vector<std::string>& entries);
// The room itself and every room it reaches through USES.
std::set<std::string> reachable(const RoomGraph& graph, const std::string& room);

struct SourceFile {
  std::string path;  // relative to the source root: "common/scene/obj_loader.cpp"
  std::string text;
};
// One line per include that breaks the rule, "common/scene/x.cpp includes
// common/render/y.h: scene does not use render"; none when the files keep it.
std::vector<std::string> include_violations(const RoomGraph& graph,
                                            const std::vector<SourceFile>& files);

// A room's library as `nm` lists it: the symbols its objects define and those they need.
struct RoomSymbols {
  std::set<std::string> defined, undefined;
};
// One line per room that needs a symbol that only a room of its own top folder, outside its
// reach, defines.
std::vector<std::string> symbol_violations(const RoomGraph& graph,
                                           const std::map<std::string, RoomSymbols>& symbols);

}  // namespace rvr::layering
