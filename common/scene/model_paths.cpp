// SPDX-License-Identifier: Apache-2.0
#include "common/scene/model_paths.h"

#include <algorithm>
#include <cctype>
#include <vector>

namespace rvr {

namespace {

bool same_ignoring_case(const std::string& a, const std::string& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

// `relative`'s components matched one by one below `base`, each exactly or else in any case.
std::optional<std::filesystem::path> match_components(const std::filesystem::path& base,
                                                      const std::filesystem::path& relative) {
  std::error_code ec;
  std::filesystem::path at = base;
  for (const std::filesystem::path& component : relative) {
    const std::string name = component.string();
    if (name.empty() || name == ".") continue;
    if (name == ".." || std::filesystem::exists(at / component, ec)) {
      at /= component;
      continue;
    }
    std::vector<std::string> matches;
    for (const auto& entry : std::filesystem::directory_iterator(at, ec))
      if (same_ignoring_case(entry.path().filename().string(), name))
        matches.push_back(entry.path().filename().string());
    if (matches.empty()) return std::nullopt;
    at /= *std::min_element(matches.begin(), matches.end());
  }
  return std::filesystem::is_regular_file(at, ec) ? std::optional(at) : std::nullopt;
}

}  // namespace

std::optional<std::filesystem::path> find_model_file(const std::filesystem::path& folder,
                                                     const std::string& name) {
  std::error_code ec;
  std::string slashed = name;
  std::replace(slashed.begin(), slashed.end(), '\\', '/');
  for (const std::string& candidate : {name, slashed}) {
    std::filesystem::path path(candidate);
    if (path.is_relative()) path = folder / path;
    if (std::filesystem::is_regular_file(path, ec)) return path.lexically_normal();
  }
  const std::filesystem::path path(slashed);
  const std::optional<std::filesystem::path> found =
      path.is_absolute() ? match_components(path.root_path(), path.relative_path())
                         : match_components(folder.empty() ? "." : folder, path);
  if (found) return found->lexically_normal();
  return std::nullopt;
}

std::optional<std::filesystem::path> find_foreign_model_file(const std::filesystem::path& folder,
                                                             const std::string& name) {
  std::string slashed = name;
  std::replace(slashed.begin(), slashed.end(), '\\', '/');
  // "C:/..." is a Windows absolute path; on this system it reads as relative.
  const bool drive = slashed.size() > 2 && std::isalpha(static_cast<unsigned char>(slashed[0])) &&
                     slashed[1] == ':' && slashed[2] == '/';
  if (!drive && !std::filesystem::path(slashed).is_absolute()) return std::nullopt;
  const std::string file = std::filesystem::path(slashed).filename().string();
  if (file.empty()) return std::nullopt;
  return find_model_file(folder, file);
}

}  // namespace rvr
