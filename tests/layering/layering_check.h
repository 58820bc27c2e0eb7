#pragma once
// The layering rule of common/ (common/CMakeLists.txt): a room uses only the rooms it names,
// and through them the rooms below; the renderer folders use common/ and never each other.
// Checked two ways, on what the compiler and the linker see: the includes of every source
// file, and the symbols each room's library needs from the others.
#include <map>
#include <set>
#include <string>
#include <vector>

namespace rvr::layering {

// Room -> the rooms it names in USES.
using RoomGraph = std::map<std::string, std::set<std::string>>;

// "util:" "image:util" "scene:util,image,view" (common/CMakeLists.txt's RVR_ROOMS entries).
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
// One line per room that needs a symbol only a room outside its reach defines.
std::vector<std::string> symbol_violations(const RoomGraph& graph,
                                           const std::map<std::string, RoomSymbols>& symbols);

}  // namespace rvr::layering
