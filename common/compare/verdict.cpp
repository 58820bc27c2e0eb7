// SPDX-License-Identifier: Apache-2.0
#include "common/compare/verdict.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/compare/compare.h"
#include "common/util/error.h"
#include "common/util/json_number.h"

namespace rvr {

namespace {

// What the default mismatch limit is, in messages and JSON.
constexpr const char* kNearEdgeLimitName = "share within reach of an edge";

// "12.3": three significant digits, as the report shows percents.
std::string percent_text(double percent) {
  std::ostringstream s;
  s << std::setprecision(3) << percent;
  return s.str();
}

double percent_of(uint64_t part, uint64_t whole) {
  return whole ? 100.0 * double(part) / double(whole) : 0.0;
}

// part is more than `percent` percent of whole, without dividing: 1 of 200 is exactly 0.5%.
bool over_percent(uint64_t part, uint64_t whole, double percent) {
  return 100.0 * double(part) > percent * double(whole);
}

// "0.0118 (3/255)"
std::string difference_text(double difference) {
  return number_text(difference) + " (" + std::to_string(std::lround(difference * 255.0)) + "/255)";
}

}  // namespace

nlohmann::json Thresholds::to_json() const {
  nlohmann::json j = {{"fail", fail},
                      {"failpercent", fail_percent},
                      {"allowfailures", allow_failures},
                      {"warn", warn},
                      {"warnpercent", warn_percent},
                      {"max_unexplained", max_unexplained},
                      {"depth_tolerance", depth_tolerance}};
  put_number(j, "hardfail", hard_fail);
  if (max_mismatch_percent) {
    j["max_mismatch_percent"] = *max_mismatch_percent;
  } else {  // the default: the measured share within reach of an edge
    j["max_mismatch_percent"] = nullptr;
    j["max_mismatch_percent_is"] = kNearEdgeLimitName;
  }
  return j;
}

double VerdictFigures::mismatch_percent() const {
  return percent_of(judged_mismatches(), covered_samples);
}

double VerdictFigures::near_edge_percent() const {
  return percent_of(near_edge_samples, covered_samples);
}

nlohmann::json VerdictFigures::to_json() const {
  nlohmann::json j = {
      {"covered_samples", covered_samples},       {"near_edge_samples", near_edge_samples},
      {"near_edge_percent", near_edge_percent()}, {"id_mismatches", id_mismatches},
      {"coplanar_ties", coplanar_ties},           {"crossing_ties", crossing_ties},
      {"mismatch_percent", mismatch_percent()},   {"unexplained", unexplained},
      {"pixels_judged", pixels_judged},           {"pixels_failing", pixels_failing},
      {"pixels_warning", pixels_warning},         {"max_difference", max_difference},
      {"depth_compared", depth_compared}};
  put_number(j, "max_depth_difference", max_depth_difference);
  return j;
}

VerdictFigures verdict_figures(const FrameComparison& c, const Thresholds& t) {
  assert(c.pixel_agreement.size() == c.pixel_difference.size());
  VerdictFigures f;
  f.covered_samples = c.covered;
  f.near_edge_samples = c.near_edge;
  f.id_mismatches = c.id_mismatches;
  f.coplanar_ties = c.coplanar_ties;
  f.crossing_ties = c.crossing_ties;
  f.unexplained = c.unexplained;
  f.first_unexplained = c.first_unexplained;
  f.depth_compared = c.depth_compared;
  f.max_depth_difference = c.max_depth_difference;
  f.worst_depth = c.worst_depth;
  for (size_t p = 0; p < c.pixel_agreement.size(); ++p) {
    if (c.pixel_agreement[p] != PixelAgreement::Agree) continue;
    const double d = double(c.pixel_difference[p]) / 255.0;
    ++f.pixels_judged;
    f.pixels_failing += d > t.fail;
    f.pixels_warning += d > t.warn;
    f.max_difference = std::max(f.max_difference, d);
  }
  return f;
}

std::string_view to_string(VerdictLevel level) {
  switch (level) {
    case VerdictLevel::Pass: return "PASS";
    case VerdictLevel::Warn: return "WARN";
    case VerdictLevel::Fail: return "FAIL";
  }
  return "";
}

std::string Verdict::line() const { return std::string(to_string(level)) + ": " + reason; }

nlohmann::json Verdict::to_json() const {
  return {{"level", std::string(to_string(level))},
          {"reason", reason},
          {"thresholds", thresholds.to_json()},
          {"mismatch_limit_percent", mismatch_limit_percent},
          {"figures", figures.to_json()}};
}

Verdict judge(const VerdictFigures& f, const Thresholds& t) {
  // The mismatch limit: the one given, or the share within reach of an edge, whose count is
  // compared itself (no rounding of a percent between them).
  const double limit = t.max_mismatch_percent.value_or(f.near_edge_percent());
  const bool over_limit =
      t.max_mismatch_percent
          ? over_percent(f.judged_mismatches(), f.covered_samples, *t.max_mismatch_percent)
          : f.judged_mismatches() > f.near_edge_samples;
  Verdict v{VerdictLevel::Pass, "", t, f, limit};
  std::string aside;
  if (f.coplanar_ties) aside = std::to_string(f.coplanar_ties) + " coplanar";
  if (f.crossing_ties)
    aside += (aside.empty() ? "" : " and ") + std::to_string(f.crossing_ties) + " crossing";
  const std::string mismatches =
      percent_text(f.mismatch_percent()) + "% of covered samples see another triangle" +
      (aside.empty() ? "" : ", " + aside + " ties aside") + " (limit " + percent_text(limit) + "%" +
      (t.max_mismatch_percent ? "" : std::string(", the ") + kNearEdgeLimitName) + ")";
  auto pixels_over = [&](uint64_t n, double limit) {
    return std::to_string(n) + " of " + std::to_string(f.pixels_judged) + " pixels (" +
           percent_text(percent_of(n, f.pixels_judged)) + "%) differ by more than " +
           number_text(limit);
  };

  // Step 1: visibility.
  if (f.unexplained > t.max_unexplained) {
    v.level = VerdictLevel::Fail;
    v.reason = std::to_string(f.unexplained) +
               " samples see another triangle with no edge or depth tie to explain it (limit " +
               std::to_string(t.max_unexplained) + ")";
    if (!f.first_unexplained.empty()) v.reason += "; the first: " + f.first_unexplained;
    return v;
  }
  if (over_limit) {
    v.level = VerdictLevel::Fail;
    v.reason = mismatches;
    return v;
  }

  // Step 2: depth, where both see the same triangle.
  if (f.max_depth_difference > t.depth_tolerance) {
    v.level = VerdictLevel::Fail;
    v.reason = "a sample's depth differs by " + number_text(f.max_depth_difference) +
               " of itself (limit " + number_text(t.depth_tolerance) + ")";
    if (!f.worst_depth.empty()) v.reason += " at " + f.worst_depth;
    return v;
  }

  // Step 3: colour, idiff's rule.
  if (f.max_difference > t.hard_fail) {
    v.level = VerdictLevel::Fail;
    v.reason = "a pixel differs by " + difference_text(f.max_difference) + " (hardfail " +
               number_text(t.hard_fail) + ")";
    return v;
  }
  if (f.pixels_failing > t.allow_failures &&
      over_percent(f.pixels_failing, f.pixels_judged, t.fail_percent)) {
    v.level = VerdictLevel::Fail;
    v.reason = pixels_over(f.pixels_failing, t.fail) + " (failpercent " +
               number_text(t.fail_percent) + "%, allowfailures " +
               std::to_string(t.allow_failures) + ")";
    return v;
  }
  if (f.pixels_warning > 0 && over_percent(f.pixels_warning, f.pixels_judged, t.warn_percent)) {
    v.level = VerdictLevel::Warn;
    v.reason = pixels_over(f.pixels_warning, t.warn) + " (warnpercent " +
               number_text(t.warn_percent) + "%)";
    return v;
  }
  v.reason = mismatches + ", " + std::to_string(f.unexplained) + " unexplained; " +
             pixels_over(f.pixels_warning, t.warn) + ", the largest by " +
             difference_text(f.max_difference);
  return v;
}

Verdict judge(const FrameComparison& comparison, const Thresholds& thresholds) {
  return judge(verdict_figures(comparison, thresholds), thresholds);
}

size_t worst_verdict(std::span<const Verdict> verdicts) {
  assert(!verdicts.empty());
  size_t worst = 0;
  for (size_t i = 1; i < verdicts.size(); ++i)
    if (verdicts[i].level > verdicts[worst].level) worst = i;
  return worst;
}

}  // namespace rvr
