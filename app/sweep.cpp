#include "app/sweep.h"

#include <fstream>
#include <regex>
#include <set>

#include "app/arguments.h"
#include "common/scene/generators.h"
#include "common/util/error.h"

namespace rvr {

namespace {

constexpr std::string_view kDeferredSuffix = "+deferred";

std::string size_text(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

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

// A group's field: its "quick" override when quick, else its own, else the defaults'.
const nlohmann::json* lookup(const nlohmann::json& group, const nlohmann::json& defaults,
                             bool quick, const char* key) {
  if (quick && group.contains("quick") && group["quick"].contains(key)) return &group["quick"][key];
  if (group.contains(key)) return &group[key];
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

std::string BenchConfig::renderer_label() const {
  return deferred ? renderer + std::string(kDeferredSuffix) : renderer;
}

void BenchConfig::set_renderer_label(const std::string& label) {
  deferred = label.ends_with(kDeferredSuffix);
  renderer = deferred ? label.substr(0, label.size() - kDeferredSuffix.size()) : label;
}

std::string BenchConfig::name() const {
  return group + "/" + renderer_label() + "/" + scene + "/" + size_text(width, height) +
         "/spp:" + std::to_string(spp) + (stream ? "/stream" : "");
}

std::string BenchConfig::file_stem() const {
  std::string s = name();
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '.') c = '_';
  return s;
}

nlohmann::json BenchConfig::to_json() const {
  return {{"group", group},       {"axis", axis}, {"family", family}, {"renderer", renderer},
          {"deferred", deferred}, {"n", n},       {"scene", scene},   {"width", width},
          {"height", height},     {"spp", spp},   {"repeat", repeat}, {"stream", stream}};
}

BenchConfig BenchConfig::from_json(const nlohmann::json& j) {
  BenchConfig c;
  try {
    j.at("group").get_to(c.group);
    j.at("axis").get_to(c.axis);
    j.at("family").get_to(c.family);
    j.at("renderer").get_to(c.renderer);
    j.at("deferred").get_to(c.deferred);
    j.at("n").get_to(c.n);
    j.at("scene").get_to(c.scene);
    j.at("width").get_to(c.width);
    j.at("height").get_to(c.height);
    j.at("spp").get_to(c.spp);
    j.at("repeat").get_to(c.repeat);
    j.at("stream").get_to(c.stream);
  } catch (const nlohmann::json::exception& e) {
    throw_input_error(std::string("a benchmark configuration: ") + e.what());
  }
  return c;
}

uint64_t scene_triangle_count(const std::string& scene) {
  return scene.starts_with("gen:") ? make_generator(scene)->triangle_count() : 0;
}

std::string expand_scene(const std::string& family, uint64_t n) {
  std::string scene = family;
  const std::string key = "{n}";
  for (size_t at = scene.find(key); at != std::string::npos; at = scene.find(key, at))
    scene.replace(at, key.size(), std::to_string(n));
  return scene;
}

Sweep load_sweep(const std::string& path, bool quick, const std::string& only,
                 const RendererRegistry& registry) {
  std::ifstream file(path);
  if (!file) throw_input_error(path, 0, "cannot read the sweep file");
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(file);
  } catch (const nlohmann::json::parse_error& e) {
    throw_input_error(path, 0, std::string("not valid JSON: ") + e.what());
  }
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
    const int repeat =
        int(in.counts(nlohmann::json::array({need("repeat")}), where + " repeat")[0]);
    const bool stream = need("stream").get<bool>();
    for (const std::string& label : in.strings(need("renderers"), where + " renderers")) {
      BenchConfig c;
      c.group = gname;
      c.axis = axis;
      c.family = family;
      c.set_renderer_label(label);
      c.repeat = repeat;
      c.stream = stream;
      if (!registry.contains(c.renderer)) {
        missing.insert(c.renderer);
        continue;
      }
      if (stream && !registry.create(c.renderer)->can_stream()) continue;
      for (uint64_t n : ns)
        for (const std::string& size : sizes)
          for (int spp : spps) {
            c.n = n;
            c.scene = expand_scene(family, n);
            std::tie(c.width, c.height) = parse_size(size);
            c.spp = spp;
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
      if (std::regex_search(in.field(x, "a crossover", "name").get<std::string>(), pattern))
        sweep.crossovers.push_back(x);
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
