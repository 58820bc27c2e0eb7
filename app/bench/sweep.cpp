// SPDX-License-Identifier: Apache-2.0
#include "app/bench/sweep.h"

#include <fstream>
#include <regex>
#include <set>

#include "app/cli/arguments.h"
#include "common/scene/generators.h"
#include "common/util/error.h"
#include "common/util/json_text.h"

namespace rvr {

namespace {

// One sweep file's fields, read with the file's name in every error.
class SweepReader {
 public:
  explicit SweepReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw_input_error(path_, 0, where + ": " + what);
  }
  const nlohmann::json& field(const nlohmann::json& object, const std::string& where,
                              const char* key) const {
    if (!object.is_object() || !object.contains(key))
      fail(where, std::string("needs \"") + key + "\"");
    return object.at(key);
  }
  std::vector<std::string> strings(const nlohmann::json& j, const std::string& where) const {
    std::vector<std::string> out;
    for (const nlohmann::json& item : list(j, where)) {
      if (!item.is_string()) fail(where, "expected strings, got " + item.dump());
      out.push_back(item.get<std::string>());
    }
    return out;
  }
  std::vector<uint64_t> counts(const nlohmann::json& j, const std::string& where) const {
    std::vector<uint64_t> out;
    for (const nlohmann::json& item : list(j, where)) {
      // 1e7 is written as a float in JSON; a whole positive number either way.
      if (!item.is_number() || item.get<double>() < 1 || item.get<double>() > 1e12 ||
          double(uint64_t(item.get<double>())) != item.get<double>())
        fail(where, "expected whole numbers >= 1, got " + item.dump());
      out.push_back(uint64_t(item.get<double>()));
    }
    return out;
  }
  // One whole number of the repeats (processes, frames, warmup): check_repeats says the range.
  int whole(const nlohmann::json& j, const std::string& where) const {
    if (!j.is_number_integer()) fail(where, "expected a whole number, got " + j.dump());
    return j.get<int>();
  }
  std::vector<int> spps(const nlohmann::json& j, const std::string& where) const {
    std::vector<int> out;
    for (uint64_t s : counts(j, where)) {
      if (s != 1 && s != 4 && s != 16)
        fail(where, "spp must be 1, 4 or 16, got " + std::to_string(s));
      out.push_back(int(s));
    }
    return out;
  }
  const std::string& path() const { return path_; }

 private:
  std::vector<nlohmann::json> list(const nlohmann::json& j, const std::string& where) const {
    if (!j.is_array() || j.empty()) fail(where, "expected a non-empty list, got " + j.dump());
    return j.get<std::vector<nlohmann::json>>();
  }
  std::string path_;
};

// A group's field: its "quick" override when quick, else its own, else (when quick) the
// defaults' "quick", else the defaults'.
const nlohmann::json* lookup(const nlohmann::json& group, const nlohmann::json& defaults,
                             bool quick, const char* key) {
  if (quick && group.contains("quick") && group["quick"].contains(key)) return &group["quick"][key];
  if (group.contains(key)) return &group[key];
  if (quick && defaults.contains("quick") && defaults["quick"].contains(key))
    return &defaults["quick"][key];
  if (defaults.contains(key)) return &defaults[key];
  return nullptr;
}

// Whether the limits keep this configuration in (teaching variants that would take minutes,
// scenes a renderer refuses). A renderer's limit is one object or a list of them; one with
// "scene" applies only to the groups whose scene starts with it (e.g. "gen:soup").
bool within_limits(const nlohmann::json& limits, const std::string& renderer,
                   const std::string& family, uint64_t triangles, uint64_t samples) {
  if (!limits.contains(renderer)) return true;
  const nlohmann::json& given = limits[renderer];
  for (const nlohmann::json& l : given.is_array() ? given : nlohmann::json::array({given})) {
    if (l.contains("scene") && family.rfind(l["scene"].get<std::string>(), 0) != 0) continue;
    if (l.contains("max_triangles") && double(triangles) > l["max_triangles"].get<double>())
      return false;
    if (l.contains("max_work") && double(triangles) * double(samples) > l["max_work"].get<double>())
      return false;
  }
  return true;
}

}  // namespace

uint64_t scene_triangle_count(const std::string& scene) {
  return scene.starts_with("gen:") ? make_generator(scene)->triangle_count() : 0;
}

Sweep load_sweep(const std::string& path, bool quick, const std::string& only,
                 const RendererRegistry& registry) {
  const nlohmann::json root = parse_json_file(path, "a sweep file (as bench/sweep.json)");
  const SweepReader in(path);
  std::regex pattern;
  try {
    pattern = std::regex(only.empty() ? std::string(".") : only);
  } catch (const std::regex_error& e) {
    throw_input_error("--only '" + only + "': not a regular expression (" + e.what() + ")");
  }
  const nlohmann::json defaults = root.value("defaults", nlohmann::json::object());
  const nlohmann::json limits = root.value("limits", nlohmann::json::object());

  Sweep sweep;
  std::set<std::string> names, missing;
  for (const nlohmann::json& group : in.field(root, "the sweep", "groups")) {
    const std::string gname = in.field(group, "a group", "name").get<std::string>();
    const std::string where = "group " + gname;
    if (quick && !group.contains("quick")) continue;
    auto need = [&](const char* key) -> const nlohmann::json& {
      const nlohmann::json* j = lookup(group, defaults, quick, key);
      if (!j) in.fail(where, std::string("needs \"") + key + "\"");
      return *j;
    };
    const std::string axis = need("axis").get<std::string>();
    const std::string family = need("scene").get<std::string>();
    const std::vector<uint64_t> ns = in.counts(need("n"), where + " n");
    const std::vector<std::string> sizes = in.strings(need("size"), where + " size");
    const std::vector<int> spps = in.spps(need("spp"), where + " spp");
    const Repeats repeats{in.whole(need("processes"), where), in.whole(need("frames"), where),
                          in.whole(need("warmup"), where)};
    check_repeats(repeats, in.path() + ": " + where);
    const bool stream = need("stream").get<bool>();
    const BenchGroup shared{gname, axis, family, repeats, stream};
    for (const std::string& label : in.strings(need("renderers"), where + " renderers")) {
      const std::string renderer = renderer_of_label(label);
      if (!registry.contains(renderer)) {
        missing.insert(renderer);
        continue;
      }
      if (stream && !registry.create(renderer)->can_stream()) continue;
      for (uint64_t n : ns)
        for (const std::string& size : sizes)
          for (int spp : spps) {
            const auto [width, height] = parse_size(size);
            const BenchConfig c(shared, label, n, width, height, spp);
            const uint64_t samples = uint64_t(c.width) * uint64_t(c.height) * uint64_t(spp);
            const uint64_t triangles = scene_triangle_count(c.scene);
            if (!within_limits(limits, c.renderer, family, triangles, samples)) continue;
            if (!std::regex_search(c.name(), pattern)) continue;
            if (!names.insert(c.name()).second) in.fail(where, "lists " + c.name() + " twice");
            sweep.configs.push_back(c);
          }
    }
  }
  for (const std::string& r : missing)
    sweep.notes.push_back(r + " is not registered in this build: its configurations are left out");
  if (!quick && root.contains("crossovers"))
    for (const nlohmann::json& x : root["crossovers"])
      if (std::regex_search(in.field(x, "a crossover", "name").get<std::string>(), pattern)) {
        // A crossover's repeats are its own, else the defaults'.
        nlohmann::json with = x;
        for (const char* key : {"processes", "frames", "warmup"})
          if (!with.contains(key) && defaults.contains(key)) with[key] = defaults[key];
        sweep.crossovers.push_back(with);
      }
  if (!quick && root.contains("peers") && std::regex_search(std::string(kPeersGroup), pattern)) {
    const nlohmann::json& p = root["peers"];
    for (const char* key : {"threads", "rounds"}) {
      const nlohmann::json& v = in.field(p, "the peers", key);
      if (!v.is_number_integer() || v.get<int>() < 1 || v.get<int>() > 64)
        in.fail("the peers", std::string("\"") + key + "\" must be a whole number in [1, 64]");
    }
    sweep.peers = p;
  }
  return sweep;
}

}  // namespace rvr
