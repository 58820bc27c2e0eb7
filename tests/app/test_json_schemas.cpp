// SPDX-License-Identifier: Apache-2.0
// Every JSON document rvr writes against its JSON Schema in docs/schemas/ (app/cli/
// json_document.h), checked by Debian's python3-jsonschema (scripts/validate_json.py): real
// outputs of the built rvr, for each command and the variants that change what is written
// (a scene's lights, supersampling, streaming, an infinite threshold and a finite one, an
// image from elsewhere, a failed bench configuration, merged results); and documents the
// schemas must refuse, so the check is seen to fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/bench/bench_results.h"
#include "app/cli/renderers.h"
#include "app/cli/version.h"
#include "tests/common/run_rvr.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

using testing::CommandResult;
using testing::TempFolder;

const std::string kSource = RVR_SOURCE_DIR;

std::string schema(const std::string& name) { return kSource + "/docs/schemas/" + name; }

// Runs scripts/validate_json.py with Debian's Python on the files against the schema.
CommandResult validate(const std::string& schema_name, const std::vector<std::string>& files) {
  std::string arguments = kSource + "/scripts/validate_json.py " + schema(schema_name);
  for (const std::string& f : files) arguments += " " + f;
  return testing::run_rvr("/usr/bin/python3", arguments);
}

void expect_valid(const std::string& schema_name, const std::vector<std::string>& files) {
  const CommandResult r = validate(schema_name, files);
  EXPECT_EQ(r.exit_code, 0) << schema_name << ":\n" << r.output;
}

// rvr with these arguments, which must succeed (or end with `exit_code`).
void rvr(const std::string& arguments, int exit_code = 0) {
  const CommandResult r = testing::run_rvr(RVR_BINARY, arguments);
  ASSERT_EQ(r.exit_code, exit_code) << arguments << "\n" << r.output;
}

nlohmann::json read_json(const std::string& path) {
  return nlohmann::json::parse(testing::read_file(path));
}

void write_json(const std::string& path, const nlohmann::json& j) {
  std::ofstream(path) << j.dump(2) << "\n";
}

const std::string kScene = "'gen:sphere?tris=200'";
const std::string kSize = " --size 32x24";

TEST(JsonSchemas, InfoJsonIsValid) {
  TempFolder dir;
  // A scene of its own lights (a point light) and materials, and the headlight's generator.
  const std::string cornell = kSource + "/scenes/cornell_box.json";
  const CommandResult a = testing::run_rvr(RVR_BINARY, "info " + cornell + " --json");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const CommandResult b =
      testing::run_rvr(RVR_BINARY, "info " + kScene + " --json --spp 4 2>/dev/null");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const std::string first = dir.write("cornell.json", a.output);
  const std::string second = dir.write("sphere.json", b.output);
  expect_valid("info.schema.json", {first, second});
  const nlohmann::json j = read_json(first);
  EXPECT_EQ(j["rvr_version"], std::string(rvr_version()));
  EXPECT_EQ(j["rvr_git_describe"], std::string(rvr_git_describe()));
  EXPECT_EQ(j["schema_version"], 1);
}

TEST(JsonSchemas, RenderStatsAreValid) {
  TempFolder dir;
  std::vector<std::string> files;
  auto render = [&](const std::string& name, const std::string& options) {
    files.push_back(dir.path(name + ".json"));
    rvr("render " + kScene + kSize + " " + options + " --out " + dir.path(name + ".png") +
        " --stats " + files.back());
  };
  render("embree", "-r raycast:embree --spp 4 --repeat 2");
  render("stream", "-r raster:tiled --stream --shading flat");
  render("deferred", "-r raster:tiled --deferred --cull");
  // gl:llvmpipe reports facts in words too ("text"), where the build has it.
  const std::vector<std::string> names = all_renderers().names();
  if (std::find(names.begin(), names.end(), "gl:llvmpipe") != names.end())
    render("gl", "-r gl:llvmpipe");
  expect_valid("render-stats.schema.json", files);
  EXPECT_EQ(read_json(files[0])["schema_version"], 1);
}

TEST(JsonSchemas, CompareReportsAreValidWithInfiniteAndFiniteThresholds) {
  TempFolder dir;
  // The default --hardfail is infinite: null, and hardfail_is says so; the PSNR of identical
  // images is infinite too.
  rvr("compare " + kScene + kSize + " --renderers raycast:embree,raster:tiled --out " +
      dir.path("a"));
  rvr("compare " + kScene + kSize + " --renderers raycast:brute,raycast:grid,raycast:embree " +
      "--hardfail 0.5 --spp 4 --out " + dir.path("b"));
  // An image from elsewhere, with its ids and depths, and a comparison that fails.
  rvr("render " + kScene + kSize + " -r raster:bbox --out " + dir.path("c.png") + " --id-out " +
      dir.path("i.exr") + " --depth-out " + dir.path("d.exr"));
  rvr("compare " + kScene + kSize + " --image " + dir.path("c.png") + " --id-image " +
      dir.path("i.exr") + " --depth-image " + dir.path("d.exr") + " --out " + dir.path("c"));
  rvr("compare " + kScene + kSize + " --shading normal --image " + dir.path("c.png") + " --out " +
          dir.path("e"),
      3);
  const std::vector<std::string> reports = {dir.path("a/report.json"), dir.path("b/report.json"),
                                            dir.path("c/report.json"), dir.path("e/report.json")};
  expect_valid("compare-report.schema.json", reports);
  const nlohmann::json a = read_json(reports[0]);
  const nlohmann::json& thresholds = a["verdict"]["thresholds"];
  EXPECT_TRUE(thresholds["hardfail"].is_null()) << thresholds.dump();
  EXPECT_EQ(thresholds["hardfail_is"], "inf");
  EXPECT_EQ(read_json(reports[1])["verdict"]["thresholds"]["hardfail"], 0.5);
  EXPECT_EQ(read_json(reports[3])["verdict"]["level"], "FAIL");
}

TEST(JsonSchemas, BenchResultsAreValidOneByOneAndMerged) {
  TempFolder dir;
  // Two configurations that run, and one that fails (its scene file is missing).
  const std::string sweep = dir.write(
      "sweep.json",
      R"({"defaults": {"size": ["32x24"], "spp": [1], "processes": 1, "frames": 2,
                       "warmup": 1, "stream": false},
          "groups": [
            {"name": "tiny", "axis": "triangles", "scene": "gen:sphere?tris={n}",
             "n": [100, 200], "renderers": ["raster:tiled"]},
            {"name": "missing", "axis": "triangles", "scene": ")" +
          dir.path("missing_{n}.obj") + R"(", "n": [1], "renderers": ["raster:tiled"]}]})");
  const CommandResult r =
      testing::run_rvr(RVR_BINARY, "bench --sweep " + sweep + " --out " + dir.path("bench"));
  const std::vector<std::string> files = {
      dir.path("bench/results.json"), dir.path("bench/tiny.json"), dir.path("bench/missing.json")};
  const nlohmann::json results = read_json(files[0]);
  // Each configuration's one repetition and its four aggregates; the failed one's repetition.
  ASSERT_EQ(results["benchmarks"].size(), 2u * 5u + 1u) << r.output;
  EXPECT_EQ(std::count_if(results["benchmarks"].begin(), results["benchmarks"].end(),
                          [](const nlohmann::json& e) { return e.value("error_occurred", false); }),
            1)
      << r.output;
  // The group files merged, as rvr report merges them.
  write_json(dir.path("merged.json"), merge_result_files({files[1], files[2]}));
  expect_valid("bench-results.schema.json",
               {files[0], files[1], files[2], dir.path("merged.json")});
  EXPECT_EQ(read_json(dir.path("merged.json"))["schema_version"], 1);
}

// The schemas and the check refuse what they rule out: each mutation of a valid document is
// an error the validator names.
TEST(JsonSchemas, TheCheckRefusesWhatTheSchemasRuleOut) {
  TempFolder dir;
  const std::string stats = dir.path("stats.json");
  rvr("render " + kScene + kSize + " --out " + dir.path("x.png") + " --stats " + stats);
  expect_valid("render-stats.schema.json", {stats});
  const nlohmann::json good = read_json(stats);
  struct Case {
    const char* what;
    std::string text;
    const char* named;  // in the validator's output
  };
  nlohmann::json no_version = good, other_schema = good, string_inf = good, unknown = good;
  no_version.erase("rvr_version");
  other_schema["schema_version"] = 2;
  string_inf["settings"]["width"] = "inf";
  unknown["a_field_no_schema_names"] = 1;
  std::string with_infinity = good.dump();
  with_infinity.replace(with_infinity.find("\"repeat\":1"), 10, "\"repeat\":Infinity");
  const std::vector<Case> cases = {
      {"no rvr_version", no_version.dump(), "'rvr_version' is a required property"},
      {"another schema version", other_schema.dump(), "schema_version"},
      {"a string for a number", string_inf.dump(), "settings/width"},
      {"an unknown field", unknown.dump(), "a_field_no_schema_names"},
      {"Infinity, which is not JSON", with_infinity, "Infinity is not JSON"},
  };
  for (const Case& c : cases) {
    const CommandResult r = validate("render-stats.schema.json", {dir.write("bad.json", c.text)});
    EXPECT_EQ(r.exit_code, 1) << c.what << "\n" << r.output;
    EXPECT_NE(r.output.find(c.named), std::string::npos) << c.what << "\n" << r.output;
  }
  // A null without the field that says why, in a compare report's thresholds.
  const std::string report = dir.path("cmp");
  rvr("compare " + kScene + kSize + " --out " + report);
  nlohmann::json unexplained_null = read_json(report + "/report.json");
  unexplained_null["verdict"]["thresholds"].erase("hardfail_is");
  const CommandResult r =
      validate("compare-report.schema.json", {dir.write("null.json", unexplained_null.dump())});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("'hardfail_is' is a required property"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace rvr
