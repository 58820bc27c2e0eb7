// SPDX-License-Identifier: Apache-2.0
// rvr viz mismatch: one comparison of an `rvr compare` output folder as a picture for a page or
// a slide: the reference's image, the other's, and where and why they disagree (the mismatch
// picture, common/compare/compare.h), each pixel enlarged, under a title with the scene, size
// and counts from report.json, and a legend of the mismatch colours.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/cli/exit_codes.h"
#include "app/commands/compare_report.h"
#include "app/viz/chart.h"
#include "app/viz/font.h"
#include "app/viz/views.h"
#include "common/compare/compare.h"
#include "common/util/error.h"
#include "common/util/output_file.h"

namespace rvr::viz {

namespace {

constexpr int kMargin = 12;

Image read_from(const std::filesystem::path& folder, const std::string& name) {
  const std::filesystem::path path = folder / name;
  if (!std::filesystem::exists(path))
    throw_input_error(path.string() + ": missing (is " + folder.string() +
                      " an rvr compare output folder?)");
  return read_image(path.string());
}

std::vector<LegendItem> mismatch_legend() {
  auto colour = [](PixelAgreement kind) { return to_display(mismatch_colour(kind)); };
  // agreeing pixels are the reference's grey dimmed to a tenth: the brightest of them
  return {{to_display(glm::vec3(0.1f)), "agree (the reference, dimmed)"},
          {colour(PixelAgreement::EdgeTie), "edge tie: within 1/128 pixel of an edge"},
          {colour(PixelAgreement::DepthTie), "depth tie: one depth, or on the near or far plane"},
          {colour(PixelAgreement::Unexplained), "unexplained: a bug in one of the loops"}};
}

int draw_mismatch(const MismatchCommand& c, const nlohmann::json& report,
                  const std::string& report_path, std::ostream& log);

}  // namespace

int run_mismatch(const MismatchCommand& c, std::ostream& log) {
  check_output_path(c.out);
  check_image_format(c.out);
  // Step 1: the report and the comparison asked for (by default the first).
  const std::filesystem::path folder(c.folder);
  const std::filesystem::path report_path = folder / "report.json";
  std::ifstream report_file(report_path);
  if (!report_file) throw_input_error(report_path.string() + ": cannot read it");
  nlohmann::json report;
  try {
    report = nlohmann::json::parse(report_file);
  } catch (const nlohmann::json::exception& e) {
    throw_input_error(report_path.string() + ": not JSON (" + e.what() + ")");
  }
  try {
    return draw_mismatch(c, report, report_path.string(), log);
  } catch (const nlohmann::json::exception& e) {
    throw_input_error(report_path.string() + ": not the report rvr compare writes (" + e.what() +
                      ")");
  }
}

namespace {

// run_mismatch's steps 1 to 3 on the parsed report; a JSON value of the wrong type throws
// nlohmann's exception, which run_mismatch turns into an InputError.
int draw_mismatch(const MismatchCommand& c, const nlohmann::json& report,
                  const std::string& report_path, std::ostream& log) {
  const std::filesystem::path folder(c.folder);
  if (!report.is_object() || !report.contains("comparisons") ||
      !report["comparisons"].is_object() || report["comparisons"].empty())
    throw_input_error(report_path + ": no comparison in it (one renderer only?)");
  std::string name = c.comparison;
  if (name.empty()) name = report["comparisons"].begin().key();
  if (!report["comparisons"].contains(name))
    throw_input_error("--comparison '" + name + "' is not in " + report_path);
  const size_t split = name.find(" vs ");
  if (split == std::string::npos)
    throw_input_error(report_path + ": '" + name + "' is not 'REFERENCE vs OTHER'");
  const std::string reference = name.substr(0, split), other = name.substr(split + 4);
  const nlohmann::json& figures = report["comparisons"][name];
  const nlohmann::json settings = report.value("settings", nlohmann::json::object());
  const int width = settings.value("width", 0), height = settings.value("height", 0);
  const int spp = settings.value("spp", 1);
  if (!figures.is_object()) throw_input_error(report_path + ": '" + name + "' holds no figures");

  // Step 2: the three images, of one size.
  const Image images[3] = {read_from(folder, file_name_for(reference) + ".png"),
                           read_from(folder, file_name_for(other) + ".png"),
                           read_from(folder, mismatch_image_name(reference, other))};
  for (const Image& image : images)
    if (image.width != width || image.height != height)
      throw_input_error(c.folder + ": its images are not the report's " + std::to_string(width) +
                        "x" + std::to_string(height));
  const std::string captions[3] = {reference, other, "where they disagree"};

  // Step 3: the picture.
  const int scale = view_scale(c.style.scale, 3 * width, 4 * kMargin);
  const int panel = std::max(width * scale, text_width(captions[0]));
  const int picture_width = std::max(4 * kMargin + 3 * panel, kSlideWidth / 2);
  const std::vector<LegendItem> legend = mismatch_legend();
  const int top = title_height() + kMargin + label_height();
  Canvas canvas(
      picture_width,
      top + height * scale + kMargin + legend_height(picture_width - 2 * kMargin, legend) + kMargin,
      *c.style.theme);
  const uint64_t mismatches = figures.value("id_mismatches", uint64_t(0));
  const uint64_t off_edge = figures.value("id_mismatches_off_edge", uint64_t(0));
  const std::string verdict = figures.contains("verdict")
                                  ? figures["verdict"].value("level", std::string())
                                  : std::string();
  draw_title(canvas, name + ": which samples see another triangle",
             scene_and_size(report.value("scene", std::string("?")), width, height, spp) + ", " +
                 std::to_string(report.value("triangles", 0)) +
                 " triangles: " + std::to_string(mismatches) + " of " +
                 std::to_string(figures.value("covered_samples", uint64_t(0))) +
                 " covered samples differ (" + std::to_string(mismatches - off_edge) +
                 " on an edge, " + std::to_string(figures.value("depth_ties", uint64_t(0))) +
                 " depth ties, " +
                 std::to_string(figures.value("unexplained_mismatches", uint64_t(0))) +
                 " unexplained)" + (verdict.empty() ? "" : "; verdict " + verdict));
  for (int k = 0; k < 3; ++k) {
    const int x0 = kMargin + k * (panel + kMargin);
    draw_text(canvas, x0, top - label_height(), captions[k], canvas.theme().text);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        canvas.fill_rect(x0 + x * scale, top + y * scale, scale, scale,
                         to_display(images[k].pixels[size_t(y) * size_t(width) + size_t(x)]));
  }
  // Sparse disagreements (a dot a pixel) are ringed in their colour, so that they show at a
  // glance; dense ones (z-fighting) speak for themselves.
  std::vector<std::pair<glm::ivec2, Rgb>> marks;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Rgb p = to_display(images[2].pixels[size_t(y) * size_t(width) + size_t(x)]);
      for (const PixelAgreement kind :
           {PixelAgreement::EdgeTie, PixelAgreement::DepthTie, PixelAgreement::Unexplained})
        if (p == to_display(mismatch_colour(kind))) marks.emplace_back(glm::ivec2(x, y), p);
    }
  if (marks.size() * 100 <= size_t(width) * size_t(height)) {
    const int x0 = kMargin + 2 * (panel + kMargin), r = std::min(3 * scale, kMargin - 2);
    for (const auto& [at, colour] : marks)
      canvas.frame_rect(x0 + at.x * scale + scale / 2 - r, top + at.y * scale + scale / 2 - r,
                        2 * r + 1, 2 * r + 1, colour);
  }
  draw_legend(canvas, kMargin, top + height * scale + kMargin, picture_width - 2 * kMargin, legend);
  c.style.write(canvas, c.out);
  log << "wrote " << c.out << ": " << name << ", " << mismatches << " samples differ\n";
  return kExitSuccess;
}

}  // namespace

}  // namespace rvr::viz
