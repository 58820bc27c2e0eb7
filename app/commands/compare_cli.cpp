// SPDX-License-Identifier: Apache-2.0
#include "app/commands/compare_cli.h"

#include <limits>

#include "app/cli/arguments.h"
#include "app/cli/renderers.h"
#include "app/cli/value_checks.h"

namespace rvr {

namespace {

// The thresholds of a comparison's verdict (common/compare/verdict.h), with idiff's names and
// meaning for colour.
void add_threshold_options(CLI::App& app, Thresholds& t) {
  const double inf = std::numeric_limits<double>::infinity();
  // One threshold: its option, the field it sets, its help, the values it takes.
  auto threshold = [&app](const char* name, auto& field, const char* help,
                          const CLI::Validator& values) {
    app.add_option(name, field, help)->capture_default_str()->check(values);
  };
  threshold("--fail", t.fail,
            "a pixel fails where a channel differs by more than this (8-bit sRGB values "
            "scaled to [0, 1]; 0.008 is just over 2/255)",
            number_up_to(inf));
  threshold("--failpercent", t.fail_percent,
            "the comparison fails only when more than this percent of the pixels fail",
            number_up_to(100.0));
  threshold("--hardfail", t.hard_fail,
            "the comparison fails when any one pixel differs by more than this", number_up_to(inf));
  threshold("--allowfailures", t.allow_failures,
            "the comparison fails only when more than this many pixels fail", whole_number());
  threshold("--warn", t.warn, "a pixel warns where a channel differs by more than this",
            number_up_to(inf));
  threshold("--warnpercent", t.warn_percent,
            "the comparison warns only when more than this percent of the pixels warn",
            number_up_to(100.0));
  app.add_option("--max-mismatch-percent", t.max_mismatch_percent,
                 "the comparison fails when more than this percent of the covered samples see "
                 "another triangle, coplanar and crossing ties aside (default: the share of "
                 "covered samples "
                 "within 1/128 pixel of an edge, measured)")
      ->check(number_up_to(100.0));
  threshold("--max-unexplained", t.max_unexplained,
            "the comparison fails when more than this many samples see another triangle "
            "with no edge or depth tie to explain it",
            whole_number());
  threshold("--depth-tolerance", t.depth_tolerance,
            "the comparison fails when a sample that sees the same triangle in both has depths "
            "differing by more than this fraction of the larger",
            number_up_to(inf));
  app.footer(
      "Verdict, of each renderer against the first:\n"
      "  FAIL  more unexplained mismatches than --max-unexplained, or more than\n"
      "        --max-mismatch-percent of the covered samples see another triangle, or a\n"
      "        sample's depth differs by more than --depth-tolerance, or (on the\n"
      "        pixels where visibility agrees, as OpenImageIO's idiff judges colour) more than\n"
      "        --allowfailures pixels and more than --failpercent percent of them differ by\n"
      "        more than --fail, or one pixel differs by more than --hardfail;\n"
      "  WARN  else, when more than --warnpercent percent of those pixels (and at least one)\n"
      "        differ by more than --warn;\n"
      "  PASS  else.\n"
      "Exit codes: 0 pass or warn, 1 bad input, 2 a misused command line, 3 fail.");
}

}  // namespace

CompareCli::CompareCli(CLI::App& app) {
  CompareCommand& c = command_;
  cmd_ = app.add_subcommand(
      "compare", "render a scene both ways, compare the images, write them and a report");
  cmd_->add_option("scene", c.scene, "the scene: .obj, .json or gen:...")->required();
  cmd_->add_option("--renderers", c.renderers,
                   "renderers to compare, the first is the reference "
                   "(default: the fastest ray caster and rasterizer)")
      ->delimiter(',');
  settings_.add_to(*cmd_, c.settings, {.rendering = true}, "800x600", &c.load);
  cmd_->add_option("--image", c.image,
                   "check an image rendered elsewhere (.png sRGB or .exr linear, --size "
                   "pixels) against one reference renderer (--renderers NAME, default "
                   "raycast:embree); rvr info --json gives the view to render");
  cmd_->add_option("--id-image", c.id_image,
                   "with --image: its triangle ids, an EXR of one 32-bit unsigned channel per "
                   "sample (rvr render --id-out x.exr writes one)")
      ->needs("--image");
  cmd_->add_option("--depth-image", c.depth_image,
                   "with --id-image: its view depths, an EXR of one float channel per sample "
                   "(rvr render --depth-out x.exr writes one)")
      ->needs("--id-image");
  cmd_->add_option("--out,-o", c.out_dir, "output folder")->capture_default_str();
  cmd_->add_flag("--allow-empty", c.allow_empty,
                 "pass a comparison in which no sample of either image sees a triangle (by "
                 "default it fails: it compared nothing)");
  add_threshold_options(*cmd_, c.thresholds);
}

int CompareCli::run(std::ostream& log) {
  CompareCommand& c = command_;
  c.shading_given = settings_.apply(c.settings);
  c.progress = settings_.progress_mode();
  as_usage_error([&] {
    for (const std::string& name : c.renderers) (void)all_renderers().create(name);
  });
  return run_compare(c, log);
}

}  // namespace rvr
