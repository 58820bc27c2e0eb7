// SPDX-License-Identifier: Apache-2.0
#include "tests/layering/layering_check.h"

#include <regex>
#include <sstream>

namespace rvr::layering {

RoomGraph parse_room_graph(const std::vector<std::string>& entries) {
  RoomGraph graph;
  for (const std::string& entry : entries) {
    const size_t colon = entry.find(':');
    std::set<std::string>& uses = graph[entry.substr(0, colon)];
    if (colon == std::string::npos) continue;
    std::stringstream list(entry.substr(colon + 1));
    for (std::string used; std::getline(list, used, ',');)
      if (!used.empty()) uses.insert(used);
  }
  return graph;
}

std::set<std::string> reachable(const RoomGraph& graph, const std::string& room) {
  std::set<std::string> seen{room};
  std::vector<std::string> todo{room};
  while (!todo.empty()) {
    const std::string next = todo.back();
    todo.pop_back();
    const auto it = graph.find(next);
    if (it == graph.end()) continue;
    for (const std::string& used : it->second)
      if (seen.insert(used).second) todo.push_back(used);
  }
  return seen;
}

namespace {

// The folder a path starts with ("raster" for "raster/tiled/bins.cpp"), and for the folders
// that hold rooms, the room ("common/scene" for "common/scene/scene.h").
std::string owner(const std::string& path) {
  const size_t first = path.find('/');
  if (first == std::string::npos) return "";
  const std::string top = path.substr(0, first);
  if (top != "common" && top != "app") return top;
  const size_t second = path.find('/', first + 1);
  return second == std::string::npos ? top : path.substr(0, second);
}

std::string top_of(const std::string& folder) { return folder.substr(0, folder.find('/')); }

const std::set<std::string> kRendererFolders = {"raycast", "raster", "gl"};

}  // namespace

std::vector<std::string> include_violations(const RoomGraph& graph,
                                            const std::vector<SourceFile>& files) {
  static const std::regex include_line(R"re(^\s*#\s*include\s*"([^"]+)")re");
  std::vector<std::string> found;
  for (const SourceFile& file : files) {
    const std::string from = owner(file.path);
    std::stringstream lines(file.text);
    for (std::string line; std::getline(lines, line);) {
      std::smatch m;
      if (!std::regex_search(line, m, include_line)) continue;
      const std::string included = m[1];
      const std::string to = owner(included);
      std::string why;
      if (graph.count(from) && top_of(to) == top_of(from)) {
        if (!graph.count(to))
          why = top_of(from) + "/ has no room " + to;
        else if (!reachable(graph, from).count(to))
          why = from + " does not use " + to;
      } else if (from.starts_with("common/") && !to.empty() && top_of(to) != "common") {
        why = "common/ uses nothing outside it";
      } else if (kRendererFolders.count(from) && kRendererFolders.count(to) && to != from) {
        why = "no renderer folder includes another";
      }
      if (!why.empty()) found.push_back(file.path + " includes " + included + ": " + why);
    }
  }
  return found;
}

std::vector<std::string> symbol_violations(const RoomGraph& graph,
                                           const std::map<std::string, RoomSymbols>& symbols) {
  std::map<std::string, std::string> definer;  // symbol -> the room that defines it
  for (const auto& [room, table] : symbols)
    for (const std::string& symbol : table.defined) definer.emplace(symbol, room);
  std::vector<std::string> found;
  for (const auto& [room, table] : symbols) {
    const std::set<std::string> allowed = reachable(graph, room);
    for (const std::string& symbol : table.undefined) {
      const auto it = definer.find(symbol);
      if (it == definer.end() || allowed.count(it->second) || top_of(it->second) != top_of(room))
        continue;
      found.push_back(room + " needs " + symbol + ", which only " + it->second +
                      " defines: " + room + " does not use " + it->second);
    }
  }
  return found;
}

}  // namespace rvr::layering
