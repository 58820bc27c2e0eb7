// SPDX-License-Identifier: Apache-2.0
// `cmake --install` end to end: the command and its data installed into a prefix that then
// moves, as a package or a copied folder does. The installed rvr must find its sweep and the
// report's scripts beside itself (share/rvr/), not in the source tree it was built from.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/common/run_rvr.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

using testing::run_rvr;
using testing::TempFolder;

// One configuration of a few milliseconds, named so that only the installed copy has it.
const char* kInstalledSweep = R"({
  "defaults": {"size": ["64x48"], "spp": [1], "processes": 1, "frames": 1, "warmup": 0,
               "stream": false},
  "groups": [
    {"name": "installed_only", "axis": "triangles", "scene": "gen:sphere?tris={n}",
     "n": [100], "renderers": ["raster:tiled"], "quick": {"n": [100]}}
  ]
})";

TEST(Install, AMovedPrefixRendersComparesBenchesAndReports) {
  TempFolder dir;
  const std::string installed = dir.path("prefix"), moved = dir.path("moved");
  const auto install = run_rvr(
      RVR_CMAKE_COMMAND, std::string("--install ") + RVR_BUILD_DIR + " --prefix " + installed);
  ASSERT_EQ(install.exit_code, 0) << install.output;
  std::filesystem::rename(installed, moved);
  const std::string rvr = moved + "/bin/rvr";
  ASSERT_TRUE(std::filesystem::is_regular_file(moved + "/share/rvr/bench/sweep.json"));
  ASSERT_TRUE(std::filesystem::is_regular_file(moved + "/share/rvr/bench/report/make_report.py"));
  ASSERT_TRUE(std::filesystem::is_regular_file(moved + "/share/rvr/scenes/cornell_box.json"));

  const auto render = run_rvr(rvr, "render " + moved + "/share/rvr/scenes/cornell_box.json" +
                                       " --size 32x24 --out " + dir.path("cornell.png"));
  EXPECT_EQ(render.exit_code, 0) << render.output;
  EXPECT_TRUE(std::filesystem::is_regular_file(dir.path("cornell.png")));
  const auto compare = run_rvr(rvr,
                               "compare gen:sphere?tris=200 --size 32x24 "
                               "--renderers raycast:embree,raster:tiled --out " +
                                   dir.path("verdict"));
  EXPECT_EQ(compare.exit_code, 0) << compare.output;

  // The default sweep is the installed one: give it a group the source tree's lacks.
  std::ofstream(moved + "/share/rvr/bench/sweep.json") << kInstalledSweep;
  const auto bench = run_rvr(rvr, "bench --quick --out " + dir.path("bench"));
  ASSERT_EQ(bench.exit_code, 0) << bench.output;
  const nlohmann::json results =
      nlohmann::json::parse(testing::read_file(dir.path("bench/results.json")));
  ASSERT_FALSE(results["benchmarks"].empty());
  for (const nlohmann::json& e : results["benchmarks"])
    EXPECT_EQ(e["name"].get<std::string>().rfind("installed_only/", 0), 0u) << e["name"];

  const auto report =
      run_rvr(rvr, "report " + dir.path("bench/results.json") + " --out " + dir.path("report"));
  EXPECT_EQ(report.exit_code, 0) << report.output;
  EXPECT_TRUE(std::filesystem::is_regular_file(dir.path("report/report.md"))) << report.output;
}

}  // namespace
}  // namespace rvr
