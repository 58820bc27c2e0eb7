// SPDX-License-Identifier: Apache-2.0
// The `rvr` binary as a user meets it: every bad input ends in one clear line and a
// non-zero exit (1 for bad input, 2 for usage, 3 for a comparison that failed), and the main
// jobs write what they promise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <tuple>

#include "app/cli/renderers.h"
#include "common/frame/frame_files.h"
#include "common/render/memory_budget.h"
#include "tests/common/run_rvr.h"
#include "tests/common/small_filesystem.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

using testing::CommandResult;
CommandResult run(const std::string& arguments) { return testing::run_rvr(RVR_BINARY, arguments); }

// One line on stderr that names the culprit, and the exit code; returns what it printed.
CommandResult expect_error(const std::string& arguments, int exit_code, const std::string& named) {
  const CommandResult r = run(arguments);
  EXPECT_EQ(r.exit_code, exit_code) << arguments << "\n" << r.output;
  EXPECT_NE(r.output.find("rvr: error: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(named), std::string::npos)
      << "expected '" << named << "' in: " << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  return r;
}

// Bad input: exit 1.
void expect_bad_input(const std::string& arguments, const std::string& named) {
  expect_error(arguments, 1, named);
}

TEST(Cli, HelpReadsWellAndListsRenderers) {
  const CommandResult r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* s : {"render", "compare", "info", "raycast:brute", "raster:tiled", "gen:"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s;
  const CommandResult sub = run("render --help");
  EXPECT_EQ(sub.exit_code, 0);
  for (const char* s :
       {"--renderer", "--size", "--spp", "--shading", "--threads", "--repeat", "--stats"})
    EXPECT_NE(sub.output.find(s), std::string::npos) << s;
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run("").exit_code, 2);
  EXPECT_EQ(run("render").exit_code, 2);  // no scene
  EXPECT_EQ(run("render gen:sphere --no-such-option").exit_code, 2);
  EXPECT_EQ(run("frobnicate").exit_code, 2);
  EXPECT_EQ(run("render gen:sphere --spp many").exit_code, 2);
}

// A render that would not fit the memory budget is refused before any work,
// naming the estimate and the budget (exit 1: the scene is too big for this budget), and
// leaves no output; a size that does not parse is a misused command line (exit 2).
TEST(Cli, RenderOverTheMemoryBudgetIsRefusedBeforeWork) {
  testing::TempFolder dir;
  const std::string huge = "'gen:soup?tris=100000000' --size 16384x16384 --max-memory 1G";
  expect_bad_input("render " + huge + " --renderer raycast:embree --out " + dir.path("x.png"),
                   "more than the memory budget of 1.0 GiB (--max-memory)");
  EXPECT_FALSE(std::filesystem::exists(dir.path("x.png")));
  expect_bad_input(
      "render " + huge + " --renderer raster:tiled --stream --out " + dir.path("x.png"),
      "raster:tiled needs about");
  expect_bad_input("compare " + huge + " --out " + dir.path("c"), "raycast:embree needs about");
  EXPECT_FALSE(std::filesystem::exists(dir.path("c/report.md")));
  for (const char* size : {"4X", "0", "-1G", "G"})
    EXPECT_EQ(run(std::string("render gen:sphere --max-memory ") + size).exit_code, 2) << size;
}

// Without --max-memory the budget is 80% of the machine's memory: this command needs about
// 30 GiB.
TEST(Cli, HugeRenderIsRefusedByTheDefaultBudget) {
  RenderSettings settings;
  settings.width = settings.height = 16384;
  const uint64_t estimate =
      all_renderers()
          .create("raycast:embree")
          ->estimate_memory(in_memory_scene({100'000'000, 300'000'000}), settings)
          .total();
  if (estimate <= default_memory_budget())
    GTEST_SKIP() << "this machine's default budget (" << memory_size_text(default_memory_budget())
                 << ") holds the render's " << memory_size_text(estimate);
  testing::TempFolder dir;
  expect_bad_input(
      "render 'gen:soup?tris=100000000' --renderer raycast:embree --size "
      "16384x16384 --out " +
          dir.path("x.png"),
      "80% of this machine's memory");
}

TEST(Cli, BadInputNamesTheCulprit) {
  testing::TempFolder dir;
  const std::string out = " --out " + dir.path("x.png");
  expect_bad_input("render /nonexistent.obj" + out, "/nonexistent.obj");
  const std::string malformed = dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 oops\nf 1 2 3\n");
  expect_bad_input("render " + malformed + out, "bad.obj:3");
  const std::string nan_vertex = dir.write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  expect_bad_input("render " + nan_vertex + out, "nan.obj:2");
  const std::string inf_vertex = dir.write("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n");
  expect_bad_input("render " + inf_vertex + out, "inf.obj:3");
  const std::string bad_json = dir.write("bad.json", "{\n\"meshes\": [\n}\n");
  expect_bad_input("render " + bad_json + out, "bad.json:3");
  expect_bad_input("render gen:cube" + out, "gen:cube");
}

// A value out of range, an unknown name, an option that does not apply: a misused command
// line, exit 2, in one line naming the value, before anything is loaded or written.
void expect_usage_error(const std::string& arguments, const std::string& named) {
  expect_error(arguments, 2, named);
}

TEST(Cli, OutOfRangeAndInapplicableOptionsAreUsageErrors) {
  testing::TempFolder dir;
  // the scene does not exist: each is refused before it is looked for
  const std::string render = "render /nonexistent.obj --out " + dir.path("x.png");
  expect_usage_error(render + " --renderer raycast:magic", "raycast:magic");
  expect_usage_error(render + " --size 0x0", "0x0");
  expect_usage_error(render + " --size 0x100", "0x100");
  expect_usage_error(render + " --size 100000x100000", "100000x100000");
  expect_usage_error(render + " --size wide", "wide");
  expect_usage_error(render + " --spp 2", "2");
  expect_usage_error(render + " --spp 3", "3");
  expect_usage_error(render + " --shading toon", "toon");
  expect_usage_error(render + " --option nonsense=1 -r raycast:embree", "nonsense");
  expect_usage_error(render + " --option spans=x -r raster:tiled", "spans");
  expect_usage_error(render + " --wireframe zigzag -r raster:bbox", "zigzag");
  expect_usage_error(render + " --threads -1", "-1");
  expect_usage_error(render + " --threads -3", "-3");
  expect_usage_error(render + " --threads 2000000000 -r raster:tiled", "2000000000");
  expect_usage_error(render + " --repeat 0", "--repeat must be 1 to 1000, got 0");
  expect_usage_error(render + " --repeat 1001", "1001");
  expect_usage_error(render + " --warmup -1", "--warmup must be 0 to 1000, got -1");
  expect_usage_error(render + " --warmup 1001", "1001");
  expect_usage_error(render + " --deferred -r raycast:embree", "--deferred is a raster option");
  expect_usage_error(render + " --deferred -r raycast:brute", "raycast:brute");
  expect_usage_error(render + " --wireframe dda -r raycast:grid", "--wireframe is a raster option");
  expect_usage_error(render + " --shadows -r raster:tiled", "--shadows needs a ray caster");
  expect_usage_error(render + " --stream -r raycast:embree", "cannot render a stream");
  expect_usage_error("info /nonexistent.obj --spp 3", "3");
  expect_usage_error("info /nonexistent.obj --size 0x0", "0x0");
  expect_usage_error("compare /nonexistent.obj --renderers raycast:embree,raster:magic",
                     "raster:magic");
  expect_usage_error("compare /nonexistent.obj --threads -1", "-1");
  EXPECT_EQ(dir.files(), std::vector<std::string>{});
  // and what does apply still renders
  EXPECT_EQ(run("render gen:sphere?tris=200 --size 16x16 -r raster:bbox --deferred --wireframe dda "
                "--out " +
                dir.path("x.png"))
                .exit_code,
            0);
}

// Every subcommand that takes the render settings reads them through one parser: the same bad
// value is a misused command line (exit 2) with the same one-line message under each, before
// the scene is looked for or anything written.
TEST(Cli, ABadSettingIsTheSameUsageErrorUnderEverySubcommand) {
  testing::TempFolder dir;
  const std::string scene = " /nonexistent.obj", image = " --out " + dir.path("x.png");
  // The first five take --spp as well as --size.
  const std::vector<std::string> commands = {"render" + scene + image,
                                             "compare" + scene + " --out " + dir.path("out"),
                                             "info" + scene,
                                             "viz cost" + scene + image,
                                             "viz memory" + scene + image,
                                             "viz order" + scene + " --out " + dir.path("x.gif"),
                                             "viz clip" + scene + image,
                                             "viz grid" + scene + image};
  for (const auto& [bad, value, taken_by] :
       {std::tuple{" --size wide", "wide", 8}, std::tuple{" --spp 3", "3", 5}}) {
    const CommandResult first = expect_error(commands.front() + bad, 2, value);
    for (int i = 1; i < taken_by; ++i) {
      const CommandResult r = run(commands[i] + bad);
      EXPECT_EQ(r.exit_code, 2) << commands[i] << bad << "\n" << r.output;
      EXPECT_EQ(r.output, first.output) << commands[i] << bad;
    }
  }
  EXPECT_EQ(dir.files(), std::vector<std::string>{});
}

// More threads than the machine runs at once: TBB would ignore the rest with a paragraph of
// its own on stderr; rvr uses what there is and says so in one line.
TEST(Cli, ThreadsBeyondTheMachineAreLoweredWithANote) {
  testing::TempFolder dir;
  for (const char* renderer : {"raycast:embree", "raster:tiled"}) {
    const CommandResult r =
        run(std::string("render gen:sphere?tris=200 --threads 1024 -r ") + renderer +
            " --size 16x16 --out " + dir.path("x.png") + " --stats " + dir.path("s.json"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("rvr: note: --threads 1024 is more than the "), std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find("TBB"), std::string::npos) << r.output;
    std::ifstream in(dir.path("s.json"));
    const int used = nlohmann::json::parse(in)["settings"]["threads"].get<int>();
    EXPECT_GE(used, 1);
    EXPECT_LT(used, 1024);
  }
  const CommandResult one =
      run("render gen:sphere?tris=200 --threads 1 --size 16x16 --out " + dir.path("x.png"));
  EXPECT_EQ(one.output.find("note"), std::string::npos) << one.output;
}

TEST(Cli, ARepeatedOptionOrParameterIsBadInput) {
  // Once in the settings' map the second value would silently win; refused where it is read.
  testing::TempFolder dir;
  const std::string out = " --out " + dir.path("x.png");
  expect_usage_error("render gen:sphere -r raster:tiled --option spans=4 --option spans=8" + out,
                     "option spans is given twice (spans=4, then spans=8)");
  expect_bad_input("render 'gen:sphere?tris=10&tris=20'" + out, "parameter tris is given twice");
  expect_bad_input("info 'gen:plane?jitter=0.1&seed=2&jitter=0.2'", "jitter=0.2");
  EXPECT_FALSE(std::filesystem::exists(dir.path("x.png")));
}

TEST(Cli, HelpListsEveryRendererOptionAndGeneratorParameter) {
  // Written from the same tables that parse them (common/util/options.h).
  const CommandResult r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* s :
       {"--option density=X", "--option quality=low|medium|high", "--option mode=packet|",
        "--option depth_test=on|off", "--option spans=N", "gen:plane", "jitter=X", "seed=N",
        "gen:soup", "size=X", "layers=N", "a whole number in [0, 64], default 32"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
}

TEST(Cli, AbsurdSizeIsRefusedWithoutTouchingTheScene) {
  // Refused before loading or allocating anything: a missing scene is not even noticed.
  const CommandResult r = run("render /nonexistent.obj --size 100000x100000");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("100000x100000"), std::string::npos) << r.output;
}

TEST(Cli, RenderWritesImageDepthIdAndStats) {
  testing::TempFolder dir;
  const CommandResult r =
      run("render gen:sphere?tris=2000 -r raycast:brute --size 48x32 --repeat 3 --warmup 2 --out " +
          dir.path("c.png") + " --depth-out " + dir.path("d.exr") + " --id-out " +
          dir.path("i.png") + " --stats " + dir.path("s.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // each output, and no temporary beside them
  EXPECT_EQ(dir.files(), (std::vector<std::string>{"c.png", "d.exr", "i.png", "s.json"}));
  std::ifstream in(dir.path("s.json"));
  const nlohmann::json stats = nlohmann::json::parse(in);
  EXPECT_EQ(stats["renderer"], "raycast:brute");
  EXPECT_EQ(stats["repeat"], 3);
  EXPECT_EQ(stats["warmup"], 2);
  // every timed frame's phases, the warm-up frames left out, behind the medians
  std::vector<double> render_seconds = stats["frame_seconds"]["render"];
  ASSERT_EQ(render_seconds.size(), 3u);
  std::sort(render_seconds.begin(), render_seconds.end());
  EXPECT_EQ(render_seconds[1], stats["seconds"]["render"].get<double>());
  EXPECT_GT(stats["timed_cpu_seconds"].get<double>(), 0.0);
  EXPECT_GE(stats["timed_wall_seconds"].get<double>(), render_seconds[0] * 3);
  EXPECT_EQ(stats["settings"]["width"], 48);
  EXPECT_EQ(stats["counters"]["rays"], 48 * 32);
  EXPECT_GT(stats["seconds"]["render"].get<double>(), 0.0);
  EXPECT_GT(stats["memory"]["framebuffers"]["peak_bytes"].get<int64_t>(), 0);
  // the process held at least the frame the ledger booked
  EXPECT_GE(stats["process_peak_rss_bytes"].get<int64_t>(),
            stats["memory"]["framebuffers"]["peak_bytes"].get<int64_t>());
}

TEST(Cli, InfoPrintsCountsAndExpectedMemory) {
  const CommandResult r = run("info gen:sphere?tris=1000 --size 640x480");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* s :
       {"triangles  1020", "bounds", "materials", "raycast:embree", "raster:tiled", "MiB"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
}

// Where two renderers agree, the default thresholds pass: one line says so, exit 0, and the
// verdict with its thresholds and figures is in both reports.
TEST(Cli, CompareWritesImagesAReportAndAPassingVerdict) {
  testing::TempFolder dir;
  const CommandResult r = run("compare gen:sphere?tris=5000 --size 96x64 --out " + dir.path("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(dir.files(),
            (std::vector<std::string>{"out/raster_tiled.png", "out/raster_tiled_id.png",
                                      "out/raycast_embree.png", "out/raycast_embree_id.png",
                                      "out/raycast_embree_vs_raster_tiled_mismatch.png",
                                      "out/report.json", "out/report.md"}));
  EXPECT_NE(r.output.find("\nPASS: "), std::string::npos) << r.output;
  std::ifstream in(dir.path("out/report.json"));
  const nlohmann::json report = nlohmann::json::parse(in);
  const nlohmann::json& cmp = report["comparisons"]["raycast:embree vs raster:tiled"];
  EXPECT_GT(cmp["covered_samples"].get<int>(), 1000);
  EXPECT_EQ(cmp["id_mismatches_off_edge"], 0);
  EXPECT_EQ(report["verdict"]["level"], "PASS");
  EXPECT_EQ(report["verdict"]["comparison"], "raycast:embree vs raster:tiled");
  EXPECT_EQ(cmp["verdict"]["level"], "PASS");
  EXPECT_EQ(cmp["verdict"]["thresholds"]["fail"], 0.008);
  EXPECT_TRUE(cmp["verdict"]["thresholds"]["max_mismatch_percent"].is_null());
  EXPECT_EQ(cmp["verdict"]["thresholds"]["max_mismatch_percent_is"],
            "share within reach of an edge");
  EXPECT_GT(cmp["verdict"]["figures"]["pixels_judged"].get<int>(), 0);
  std::ifstream md_in(dir.path("out/report.md"));
  const std::string md((std::istreambuf_iterator<char>(md_in)), {});
  EXPECT_NE(md.find("**Verdict: PASS**"), std::string::npos) << md;
  EXPECT_NE(md.find("blue: edge tie"), std::string::npos) << md;
}

// Thresholds the renderers do not meet: exit 3, one FAIL line naming the figure and its
// limit, and the verdict in report.json.
TEST(Cli, CompareExitsThreeWhenTheRenderersDisagreeBeyondTheThresholds) {
  testing::TempFolder dir;
  // The sphere's silhouette and shared edges hold ties, which a zero limit does not allow.
  const CommandResult r =
      run("compare gen:sphere?tris=5000 --size 96x64 --spp 4 "
          "--max-mismatch-percent 0 --out " +
          dir.path("out"));
  ASSERT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("\nFAIL: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("of covered samples see another triangle (limit 0%)"), std::string::npos)
      << r.output;
  std::ifstream in(dir.path("out/report.json"));
  const nlohmann::json report = nlohmann::json::parse(in);
  EXPECT_EQ(report["verdict"]["level"], "FAIL");
  EXPECT_EQ(report["verdict"]["thresholds"]["max_mismatch_percent"], 0.0);
  EXPECT_GT(report["verdict"]["figures"]["id_mismatches"].get<int>(), 0);
}

TEST(Cli, CompareHelpListsThresholdsAndExitCodes) {
  const CommandResult r = run("compare --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* s :
       {"--fail", "--failpercent", "--hardfail", "--allowfailures", "--warn", "--warnpercent",
        "--max-mismatch-percent", "--max-unexplained", "0.008",
        "Exit codes: 0 pass or warn, 1 bad input, 2 a misused command line, 3 fail"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
}

TEST(Cli, ThresholdsOutOfRangeAreUsageErrors) {
  for (const char* option :
       {"--fail -0.1", "--fail nan", "--failpercent 101", "--warn x", "--allowfailures -1",
        "--max-unexplained 1.5", "--max-mismatch-percent -1"}) {
    const CommandResult r =
        run(std::string("compare gen:sphere --size 8x8 --out /nonexistent/x ") + option);
    EXPECT_EQ(r.exit_code, 2) << option << "\n" << r.output;
  }
}

// Every output is whole or absent (docs/design.md, Errors): written as temporaries, renamed
// together.

TEST(Cli, AFullFilesystemFailsWithExitOneAndLeavesNoFile) {
  testing::SmallFilesystem small;
  if (!small.mounted()) GTEST_SKIP() << small.reason();
  // Before, this wrote a truncated image and an empty stats file, and exited 0.
  const CommandResult r =
      run("render gen:sphere --size 1024x768 --out " + small.path("x.png") + " --depth-out " +
          small.path("d.exr") + " --stats " + small.path("s.json"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("wrote"), std::string::npos) << r.output;
  EXPECT_EQ(small.folder().files(), std::vector<std::string>{});
}

TEST(Cli, AStatsFileThatCannotBeWrittenLeavesNoImage) {
  testing::TempFolder dir;
  const std::string file = dir.write("file.txt", "x");
  // /proc takes no new files, even from root, but only creating one finds that out
  for (const std::string& stats : {std::string("/proc/rvr-stats.json"), file + "/s.json"}) {
    const CommandResult r = run("render gen:sphere --size 64x48 --out " + dir.path("o/x.png") +
                                " --id-out " + dir.path("o/i.png") + " --stats " + stats);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(stats), std::string::npos) << r.output;
    EXPECT_EQ(dir.files(), std::vector<std::string>{"file.txt"}) << stats;
  }
}

TEST(Cli, ACompareThatFailsMidwayLeavesNoImages) {
  // The ray caster renders shadows; the rasterizer then refuses them.
  testing::TempFolder dir;
  const CommandResult r =
      run("compare gen:sphere?tris=500 --size 64x48 --shadows --out " + dir.path("out"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("shadows"), std::string::npos) << r.output;
  EXPECT_EQ(dir.files(), std::vector<std::string>{});
}

TEST(Cli, OutputPathsAreCheckedBeforeAnythingIsLoaded) {
  // The scene does not exist: an error naming the output shows the output was checked first.
  testing::TempFolder dir;
  const std::string file = dir.write("file.txt", "x");
  std::filesystem::create_directories(dir.path("folder.png"));
  std::filesystem::create_symlink("/dev/full", dir.path("device.png"));
  const std::string render = "render /nonexistent.obj --out ";
  expect_bad_input(render + dir.path("folder.png"), "folder.png: is a folder");
  expect_bad_input(render + dir.path("device.png"), "device.png: is not a regular file");
  const CommandResult format = run(render + dir.path("x.xyz"));  // a misused command line
  EXPECT_EQ(format.exit_code, 2) << format.output;
  EXPECT_NE(format.output.find("extension .xyz"), std::string::npos) << format.output;
  expect_bad_input(render + file + "/x.png", "file.txt is not a folder");
  expect_bad_input(render + dir.path("x.png") + " --id-out " + dir.path("x.png"),
                   "named for two outputs");
  expect_bad_input(render + dir.path("x.png") + " --stats /dev/full", "/dev/full");
  expect_bad_input("compare gen:sphere --out " + file, "file.txt is not a folder");
  EXPECT_EQ(dir.files(), (std::vector<std::string>{"device.png", "file.txt"}));
}

// A mirrored mesh ("scale": [-1, 1, 1]) is lit as the unmirrored one, and --cull keeps its
// front faces: the loader turns the winding of a mirrored mesh back.
TEST(Cli, AMirroredMeshIsLitAndCulledLikeTheOriginal) {
  testing::TempFolder dir;
  dir.write("tri.obj", "v 0.2 -0.5 0\nv 0.9 -0.5 0\nv 0.2 0.6 0\nf 1 2 3\n");
  struct Look {
    int covered = 0;
    glm::vec3 mean{0.0f};
  };
  auto render = [&](const std::string& scale, const std::string& flags) {
    const std::string scene =
        dir.write("s.json", R"({"meshes": [{"source": "tri.obj", "scale": )" + scale +
                                R"(}], "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]}, )"
                                R"("background": [0, 0, 0]})");
    const CommandResult r = run("render " + scene + " --size 64x64 --shading flat " + flags +
                                " --out " + dir.path("x.png"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const Image image = read_image(dir.path("x.png"));
    Look look;
    for (const glm::vec3& p : image.pixels)
      if (p != glm::vec3(0.0f)) {
        ++look.covered;
        look.mean += p;
      }
    if (look.covered) look.mean /= float(look.covered);
    return look;
  };
  for (const char* flags : {"", "--cull", "--cull -r raster:tiled"}) {
    SCOPED_TRACE(flags);
    const Look original = render("1", flags), mirrored = render("[-1, 1, 1]", flags);
    EXPECT_GT(original.covered, 200);
    const int tolerance = original.covered / 20;  // a twentieth, in whole pixels
    EXPECT_NEAR(mirrored.covered, original.covered, tolerance);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mirrored.mean[c], original.mean[c], 2.0f / 255.0f);
  }
}

TEST(Cli, LoadWarningsArePrintedAndStrictMakesThemErrors) {
  testing::TempFolder dir;
  const std::string obj = dir.write("u.obj", "usemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  for (const char* command : {"render", "info"}) {
    const std::string out = std::string(command) == "render" ? " --out " + dir.path("x.png") : "";
    const CommandResult warned = run(std::string(command) + " " + obj + " --size 16x16" + out);
    EXPECT_EQ(warned.exit_code, 0) << warned.output;
    EXPECT_NE(warned.output.find("rvr: warning: " + obj + ":1: usemtl 'red' with no mtllib"),
              std::string::npos)
        << warned.output;
    expect_bad_input(std::string(command) + " " + obj + " --strict --size 16x16" + out,
                     "(an error under --strict)");
  }
  const CommandResult streamed =
      run("render " + obj + " --stream -r raster:tiled --size 16x16 --out " + dir.path("x.png"));
  EXPECT_NE(streamed.output.find("rvr: warning: "), std::string::npos) << streamed.output;
}

// A frame in which no sample sees a triangle of a scene that has some: said on stderr, an
// error under --strict; and a comparison of two such frames compared nothing, so it fails.
TEST(Cli, AFrameThatShowsNothingIsSaidAndAComparisonOfNothingFails) {
  testing::TempFolder dir;
  const std::string degenerate =
      dir.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 2\n");
  // a camera that looks away from the sphere
  const std::string away = dir.write("away.json",
                                     R"({"meshes": [{"source": "gen:sphere?tris=200"}],
          "camera": {"eye": [0, 0, 5], "target": [0, 0, 10]}})");
  const std::string out = " --size 16x16 --out " + dir.path("x.png");
  for (const std::string& scene : {degenerate, away}) {
    for (const char* renderer : {"raycast:embree", "raster:tiled"}) {
      const CommandResult r = run("render " + scene + " -r " + renderer + out);
      EXPECT_EQ(r.exit_code, 0) << r.output;
      EXPECT_NE(
          r.output.find("rvr: warning: " + scene + ": no sample of the image sees a triangle"),
          std::string::npos)
          << r.output;
    }
  }
  const CommandResult streamed = run("render " + degenerate + " -r raster:tiled --stream" + out);
  EXPECT_NE(streamed.output.find("no sample of the image sees a triangle"), std::string::npos)
      << streamed.output;
  std::filesystem::remove(dir.path("x.png"));
  expect_bad_input("render " + degenerate + " --strict" + out, "(an error under --strict)");
  EXPECT_FALSE(std::filesystem::exists(dir.path("x.png")));
  const CommandResult seen = run("render gen:sphere?tris=200" + out);
  EXPECT_EQ(seen.output.find("warning"), std::string::npos) << seen.output;

  const CommandResult compared =
      run("compare " + degenerate + " --size 16x16 --out " + dir.path("c"));
  EXPECT_EQ(compared.exit_code, 3) << compared.output;
  EXPECT_NE(compared.output.find("\nFAIL: no sample of either image sees a triangle"),
            std::string::npos)
      << compared.output;
  std::ifstream in(dir.path("c/report.json"));
  EXPECT_EQ(nlohmann::json::parse(in)["verdict"]["level"], "FAIL");
  const CommandResult allowed =
      run("compare " + away + " --allow-empty --size 16x16 --out " + dir.path("c"));
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_NE(allowed.output.find("\nPASS: no sample of either image sees a triangle (allowed by "
                                "--allow-empty)"),
            std::string::npos)
      << allowed.output;
}

TEST(Cli, AnEmptySceneRendersItsBackgroundOnlyWhenAskedFor) {
  testing::TempFolder dir;
  const std::string scene =
      dir.write("e.json", R"({"meshes": [], "allow_empty": true, "background": [0, 1, 0]})");
  for (const char* renderer : {"raycast:brute", "raycast:grid", "raycast:embree", "raster:full",
                               "raster:bbox", "raster:scanline", "raster:tiled"}) {
    const CommandResult r =
        run("render " + scene + " -r " + renderer + " --size 8x8 --out " + dir.path("x.png"));
    ASSERT_EQ(r.exit_code, 0) << renderer << "\n" << r.output;
    EXPECT_EQ(r.output.find("warning"), std::string::npos) << "empty as asked: " << r.output;
    for (const glm::vec3& p : read_image(dir.path("x.png")).pixels)
      EXPECT_EQ(p, glm::vec3(0, 1, 0)) << renderer;
  }
  expect_bad_input(
      "render " + dir.write("n.json", R"({"meshes": []})") + " --out " + dir.path("y.png"),
      "non-empty");
}

TEST(Cli, ACorruptTextureIsOneLine) {
  // libpng printed its own "libpng error: ..." line before ours
  testing::TempFolder dir;
  dir.write("t.png", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\x10\0\0\0\x10\x08\x02\0\0\0"
                                 "\x90\x91h6\0\0\0\x10IDATxxxx",
                                 45));
  dir.write("t.mtl", "newmtl t\nmap_Kd t.png\n");
  const std::string obj = dir.write(
      "t.obj", "mtllib t.mtl\nusemtl t\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n");
  expect_bad_input("render " + obj + " --out " + dir.path("x.png"), "t.png: cannot read image");
}

}  // namespace
}  // namespace rvr
